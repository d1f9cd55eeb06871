#pragma once

// Random surface graphs with random link lengths, for checks against brute force.

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d::testing {

/// A random simple graph on n nodes with about n * degree / 2 undirected links, geodesic
/// lengths in [0.1, 2], random unit normals and positions.
inline SurfaceGraph randomGraph(int n, double degree, std::mt19937& random) {
  SurfaceGraph graph;
  std::normal_distribution<double> gauss;
  for (int i = 0; i < n; ++i) {
    graph.positions.emplace_back(gauss(random), gauss(random), gauss(random));
    graph.normals.push_back(
        Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized());
    graph.areas.push_back(1.0);
  }
  LinkList links;
  std::uniform_real_distribution<double> length(0.1, 2.0);
  std::uniform_int_distribution<int> node(0, n - 1);
  const int count = static_cast<int>(n * degree / 2);
  for (int e = 0; e < count && n > 1; ++e) {
    const int a = node(random), b = node(random);
    if (a == b) continue;
    const double l = length(random);
    links.source.push_back(a), links.target.push_back(b), links.geodesic.push_back(l);
    links.source.push_back(b), links.target.push_back(a), links.geodesic.push_back(l);
  }
  // A pair drawn twice keeps its smallest length in both directions: still symmetric.
  assignLinks(links, graph);
  return graph;
}

/// A random 0/1 mask with the given probability of 1.
inline std::vector<std::uint8_t> randomMask(int n, double probability, std::mt19937& random) {
  std::bernoulli_distribution pick(probability);
  std::vector<std::uint8_t> mask(n);
  for (auto& m : mask) m = pick(random) ? 1 : 0;
  return mask;
}

/// The least energy (segmentationEnergy) of all 2^n labellings of a graph of n <= 20 nodes.
inline double bruteForceMinimumEnergy(const SurfaceGraph& graph, const EdgeWeights& weights,
                                      const DataTerm& data,
                                      const std::vector<std::uint8_t>& foreground,
                                      const Parameters& parameters) {
  const int n = graph.numNodes();
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> labels(n);
  for (std::uint32_t code = 0; code < (1u << n); ++code) {
    for (int i = 0; i < n; ++i) labels[i] = (code >> i) & 1u;
    best = std::min(best, segmentationEnergy(graph, weights, data, foreground, labels, parameters));
  }
  return best;
}

}  // namespace grabcut3d::testing
