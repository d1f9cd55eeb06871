#include "normal_filter_bench.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/normal_filter.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/synthetic/synthetic_scene.h"
#include "osd_frames.h"

namespace grabcut3d::bench {

bool benchNormalFilter(const std::vector<std::int64_t>& faces, int repeat, const std::string& out) {
  const Parameters::NormalFilter filter;
  std::ostringstream table;
  table << "| faces | one thread (ms) | two threads (ms) | one / two |\n| ---: | ---: | ---: | "
           "---: |\n";
  bool equal = true;
  for (const std::int64_t target : faces) {
    SyntheticSceneSpec spec;
    spec.target_faces = target;
    spec.noise = 0.1;
    const SurfaceGraph graph = buildFaceGraph(generateSyntheticScene(spec).mesh);
    std::vector<double> seconds[2];
    for (int r = 0; r < repeat; ++r) {
      std::vector<Eigen::Vector3d> normals[2];
      for (int k = 0; k < 2; ++k) {
        const int threads = (r + k) % 2 + 1;  // alternate which goes first
        Stopwatch watch;
        normals[threads - 1] = filteredNormals(graph, filter.iterations, filter.sigma, {}, threads);
        seconds[threads - 1].push_back(watch.lap());
      }
      equal = equal && normals[0] == normals[1];
    }
    const double one = median(seconds[0]), two = median(seconds[1]);
    table << "| " << graph.numNodes() << " | " << std::fixed << std::setprecision(1) << 1e3 * one
          << " | " << 1e3 * two << " | " << std::setprecision(2) << one / two << " |\n";
    std::cout << graph.numNodes() << " faces: " << 1e3 * one << " ms on one thread, " << 1e3 * two
              << " ms on two\n";
  }
  std::ofstream(out + "/normal_filter.md")
      << "# The normal filter on one thread and on two (" << repeat << " runs each, medians; "
      << std::thread::hardware_concurrency() << " cores)\n\n"
      << table.str();
  if (!equal) std::cerr << "normal-filter: one and two threads gave different normals\n";
  return equal;
}

}  // namespace grabcut3d::bench
