// grabcut3d_sweep: the parameter sweep behind the defaults (docs/parameters.md). For every
// (gamma, sigma_v, sigma_u) triple it segments every object of every generated scene from its loose
// box and prints the mean, the worst and the count below 0.95 of the per-object IoU.

#include <iomanip>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>

#include "command_line.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/synthetic/synthetic_scene.h"

namespace po = boost::program_options;
using namespace grabcut3d;

namespace {

template <typename T>
std::vector<T> parseList(const std::string& text, const char* name) {
  std::vector<T> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::stringstream field(item);
    T value;
    if (!(field >> value))
      throw Error(std::string("--") + name + ": '" + item + "' is not a number");
    values.push_back(value);
  }
  if (values.empty()) throw Error(std::string("--") + name + ": no values");
  return values;
}

struct SceneCase {
  SyntheticScene scene;
  std::shared_ptr<const SurfaceGraph> graph;
};

}  // namespace

int main(int argc, char** argv) try {
  std::string faces_list = "30000,100000,300000", seed_list = "1,3,5", noise_list = "0,0.1,0.3";
  std::string sigma_v_list = "0.5,0.75,1,1.5", sigma_u_list = "1",
              gamma_list = std::to_string(Parameters().energy.gamma);
  bool no_filter = false;
  po::options_description options(
      "usage: grabcut3d_sweep [--faces LIST] [--seeds LIST] [--noise LIST] [--sigma-v LIST] "
      "[--sigma-u LIST] [--gamma LIST] [--no-filter]\n\nLists are comma-separated. Odd seeds have "
      "the back "
      "wall, even seeds not.\n\noptions");
  options.add_options()("help,h", "show this help")(
      "faces", po::value(&faces_list)->default_value(faces_list), "scene sizes")(
      "seeds", po::value(&seed_list)->default_value(seed_list), "scene seeds")(
      "noise", po::value(&noise_list)->default_value(noise_list), "vertex noise, in voxels")(
      "sigma-v", po::value(&sigma_v_list)->default_value(sigma_v_list), "sigma_v values")(
      "sigma-u", po::value(&sigma_u_list)->default_value(sigma_u_list), "sigma_u values")(
      "gamma", po::value(&gamma_list)->default_value(gamma_list), "gamma values")(
      "no-filter", po::bool_switch(&no_filter), "without the largest-component filter");
  if (!apps::parseArguments(options, argc, argv)) return 0;

  std::vector<SceneCase> cases;
  for (std::int64_t faces : parseList<std::int64_t>(faces_list, "faces")) {
    for (std::uint32_t seed : parseList<std::uint32_t>(seed_list, "seeds")) {
      for (double noise : parseList<double>(noise_list, "noise")) {
        SyntheticSceneSpec spec;
        spec.target_faces = faces;
        spec.seed = seed;
        spec.noise = noise;
        spec.back_wall = seed % 2 == 1;
        SceneCase c{generateSyntheticScene(spec), nullptr};
        c.graph = std::make_shared<const SurfaceGraph>(buildFaceGraph(c.scene.mesh));
        cases.push_back(std::move(c));
        std::cerr << "scene " << faces << " faces, seed " << seed << ", noise " << noise << "\n";
      }
    }
  }
  std::cout << "| gamma | sigma_v | sigma_u | objects | mean IoU | worst IoU | below 0.95 |\n"
            << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (double gamma : parseList<double>(gamma_list, "gamma"))
    for (double sigma_v : parseList<double>(sigma_v_list, "sigma-v")) {
      for (double sigma_u : parseList<double>(sigma_u_list, "sigma-u")) {
        Parameters parameters;
        parameters.energy.gamma = gamma;
        parameters.energy.sigma_v = sigma_v;
        parameters.energy.sigma_u = sigma_u;
        parameters.component_filter.enabled = !no_filter;
        double sum = 0, worst = 1;
        int count = 0, below = 0;
        for (const SceneCase& c : cases) {
          const GrabCutSolver solver(c.graph, parameters);
          for (const SyntheticObject& object : c.scene.objects) {
            const SegmentationResult result = solver.segment(Prompt::ofBoxes({object.loose_box}));
            std::vector<std::uint8_t> truth(c.scene.face_labels.size());
            for (std::size_t f = 0; f < truth.size(); ++f)
              truth[f] = c.scene.face_labels[f] == object.label;
            const double iou = scoreBinary(result.labels, truth).iou();
            sum += iou, worst = std::min(worst, iou), ++count, below += iou < 0.95;
          }
        }
        std::cout << std::fixed << std::setprecision(4) << "| " << gamma << " | " << sigma_v
                  << " | " << sigma_u << " | " << count << " | " << sum / count << " | " << worst
                  << " | " << below << " |\n";
      }
    }
  return 0;
} catch (const std::exception& error) {
  std::cerr << "grabcut3d_sweep: " << error.what() << "\n";
  return 2;
}
