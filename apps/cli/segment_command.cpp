// grabcut3d segment: one mesh, one prompt file, the object's labels (and mesh, and a report).

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "parameter_options.h"
#include "progress.h"

namespace grabcut3d::cli {

namespace po = boost::program_options;

int runSegment(const std::vector<std::string>& arguments) {
  std::string mesh_path, prompt_path, labels_path, output_path, report_path, truth_path;
  int truth_object = 1;
  bool quiet = false;
  double progress_delay = 1.0;
  Parameters parameters;
  po::options_description options(
      "usage: grabcut3d segment --mesh SCENE --prompt PROMPT.json --labels OUT.txt "
      "[--output OBJECT.ply] [--report REPORT.json]\n\n"
      "Segments SCENE (.ply, .obj, .off, .stl, .vtk, .vtp) with the boxes (and corrective clicks) "
      "of\n"
      "PROMPT.json and writes one line per face (1 object, 0 rest). Files are written whole or\n"
      "not at all.\n\noptions");
  options.add_options()("help,h", "show this help")("mesh", po::value(&mesh_path)->required(),
                                                    "scene mesh")(
      "prompt", po::value(&prompt_path)->required(), "prompt JSON with one or more boxes")(
      "labels", po::value(&labels_path)->required(), "output: one 0/1 line per face")(
      "output", po::value(&output_path), "output: the object as a binary PLY mesh")(
      "report", po::value(&report_path), "output: JSON report (counts, energy, timings)")(
      "truth", po::value(&truth_path), "per-face ground-truth ids: print the IoU")(
      "object", po::value(&truth_object)->default_value(1), "the id of the object in --truth")(
      "quiet", po::bool_switch(&quiet), "no progress lines on stderr")(
      "progress-delay", po::value(&progress_delay)->default_value(1.0),
      "seconds a step (reading, the box region, each cut) runs before its progress is shown on "
      "stderr");
  po::options_description parameter_options("parameters (docs/parameters.md)");
  apps::addParameterOptions(parameter_options, parameters, apps::ParameterDefaults::kShown);
  options.add(parameter_options);
  if (!parseArguments(options, arguments)) return 0;
  validateParameters(parameters);
  if (!(progress_delay >= 0.0) || !std::isfinite(progress_delay))
    throw Error("--progress-delay: expected a finite number of seconds >= 0, got " +
                std::to_string(progress_delay));
  apps::Progress progress("grabcut3d segment", quiet,
                          std::chrono::milliseconds(std::llround(progress_delay * 1000.0)));

  // Everything is read and checked before anything is written.
  for (const std::string* path : {&labels_path, &output_path, &report_path}) {
    if (!path->empty()) requireWritableFilePath(*path);
  }
  const PromptFile prompt = readPromptWithClicks(prompt_path);
  const std::vector<BoxPrompt>& boxes = prompt.boxes;
  Stopwatch watch;
  progress.start("reading " + mesh_path);
  auto mesh = std::make_shared<pcl::PolygonMesh>(loadMesh(mesh_path));
  progress.finish();
  const double load_seconds = watch.lap();
  const std::int64_t num_faces = static_cast<std::int64_t>(mesh->polygons.size());
  std::vector<std::int32_t> truth;
  if (!truth_path.empty()) truth = readLabels(truth_path, num_faces);

  watch.lap();  // reading the truth file is not segmentation
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  grabcut.setBoxes(boxes);
  grabcut.setClicks(prompt.clicks);
  grabcut.setParameters(parameters);
  grabcut.setStageListener(
      [&](const std::string& stage) { progress.start(apps::stageWords(stage)); });
  pcl::PolygonMesh object;
  pcl::PointIndices object_faces;
  try {
    if (output_path.empty()) {
      grabcut.segment(object_faces);
    } else {
      grabcut.segment(object);
    }
  } catch (const Error& error) {
    // The library names the element ("mesh: face 12 ..."); the user needs the file too.
    const std::string message = error.what();
    if (message.rfind("mesh: ", 0) == 0) throw Error(mesh_path + ": " + message.substr(6));
    if (message.rfind("click ", 0) == 0) throw Error(prompt_path + ": " + message);
    throw;
  }
  progress.finish();
  const double total_after_load = watch.lap();
  const SegmentationResult& result = grabcut.getResult();
  if (result.initial_foreground == 0) {
    throw Error(prompt_path + ": no face of " + mesh_path +
                " lies inside the box(es): nothing to segment");
  }

  nlohmann::json report = {{"mesh", mesh_path},
                           {"prompt", prompt_path},
                           {"faces", num_faces},
                           {"boxes", boxes.size()},
                           {"clicks", prompt.clicks.size()},
                           {"clicked_faces", grabcut.getClickedFaces()},
                           {"faces_in_boxes", result.initial_foreground},
                           {"object_faces", result.object_nodes},
                           {"iterations", result.iterations},
                           {"converged", result.converged},
                           {"fallback", result.fallback},
                           {"refused_iteration", result.refused_iteration},
                           {"gamma", result.gamma},
                           {"colour_weight", parameters.colour.weight},
                           {"colour_active", result.colour_active},
                           {"energy", result.energy},
                           {"energy_per_iteration", result.energy_per_iteration},
                           {"normalisers",
                            {{"mean_geodesic", result.weights.mean_geodesic},
                             {"mean_angular", result.weights.mean_angular},
                             {"links", result.weights.normalising_links}}}};
  const MeshTopologyReport& topology = grabcut.getTopologyReport();
  report["topology"] = {{"manifold_edges", topology.manifold_edges},
                        {"boundary_edges", topology.boundary_edges},
                        {"nonmanifold_edges", topology.nonmanifold_edges},
                        {"degenerate_faces", topology.degenerate_faces},
                        {"flipped_faces", topology.flipped_faces},
                        {"orientation_conflicts", topology.orientation_conflicts},
                        {"components", topology.components}};
  nlohmann::json timings = {{"load", load_seconds}, {"total_after_load", total_after_load}};
  for (const auto& [stage, seconds] : result.timings) timings[stage] = seconds;
  report["timings"] = timings;

  std::cout << std::fixed << std::setprecision(3);
  std::cout << "faces: " << num_faces << ", in the box(es): " << result.initial_foreground
            << (prompt.clicks.empty() ? "" : ", clicks: " + std::to_string(prompt.clicks.size()))
            << ", object: " << result.object_nodes << ", iterations: " << result.iterations
            << (result.converged ? "" : " (cap reached)") << "\n";
  if (!result.fallback.empty()) std::cout << "fallback: " << result.fallback << "\n";
  if (parameters.colour.weight > 0.0 && !result.colour_active)
    std::cout << "note: the colour term stayed off: " << mesh_path
              << " has no vertex colours (rgb / rgba), or nothing lies around the box(es)\n";
  if (!prompt.clicks.empty()) {
    std::cout << "clicked faces:";
    for (std::int64_t face : grabcut.getClickedFaces()) std::cout << " " << face;
    std::cout << "\n";
  }
  std::cout << "time: load " << load_seconds << " s, segmentation " << total_after_load << " s\n";
  if (!truth.empty()) {
    std::vector<std::uint8_t> truth_mask(truth.size());
    for (std::size_t f = 0; f < truth.size(); ++f) truth_mask[f] = truth[f] == truth_object;
    const BinaryScores scores = scoreBinary(result.labels, truth_mask);
    std::cout << "IoU against the ground truth (" << truth_path << ", object " << truth_object
              << "): " << std::setprecision(4) << scores.iou() << "\n";
    report["truth"] = {{"file", truth_path},
                       {"object", truth_object},
                       {"iou", scores.iou()},
                       {"precision", scores.precision()},
                       {"recall", scores.recall()}};
  }

  progress.start("writing " + labels_path);
  writeLabels(labels_path, result.labels);
  std::cout << "labels written to " << labels_path << "\n";
  if (!output_path.empty()) {
    saveMeshPLY(output_path, object);
    std::cout << "object mesh written to " << output_path << "\n";
  }
  if (!report_path.empty()) {
    writeTextFileAtomically(report_path, report.dump(2) + "\n");
    std::cout << "report written to " << report_path << "\n";
  }
  progress.finish();
  return 0;
}

}  // namespace grabcut3d::cli
