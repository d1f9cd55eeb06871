#include "grabcut3d/algorithm/geodesic.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

double medianLinkLength(const SurfaceGraph& graph, const std::vector<std::uint8_t>& nodes) {
  std::vector<double> lengths;
  if (nodes.empty()) {
    lengths = graph.geodesic;
  } else {
    if (nodes.size() != static_cast<std::size_t>(graph.numNodes()))
      throw Error("median link length: " + std::to_string(nodes.size()) + " flags for " +
                  std::to_string(graph.numNodes()) + " nodes");
    for (std::int32_t i = 0; i < graph.numNodes(); ++i)
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
        if (nodes[i] || nodes[graph.neighbors[k]]) lengths.push_back(graph.geodesic[k]);
  }
  if (lengths.empty()) return 0.0;
  const auto middle = lengths.begin() + lengths.size() / 2;
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

std::vector<std::int32_t> geodesicDisc(const SurfaceGraph& graph, std::int32_t centre,
                                       double radius, const std::vector<std::uint8_t>& crossable) {
  const std::int32_t n = graph.numNodes();
  if (!crossable.empty() && crossable.size() != graph.neighbors.size()) {
    throw Error("geodesic disc: " + std::to_string(crossable.size()) + " link flags for " +
                std::to_string(graph.neighbors.size()) + " links");
  }
  if (centre < 0 || centre >= n) {
    throw Error("geodesic disc: node " + std::to_string(centre) + " of a graph of " +
                std::to_string(n) + " nodes");
  }
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<std::int32_t> disc;
  distance[centre] = 0.0;
  queue.emplace(0.0, centre);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    disc.push_back(i);
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      if (!crossable.empty() && !crossable[k]) continue;
      const std::int32_t j = graph.neighbors[k];
      const double through = d + graph.geodesic[k];
      if (through <= radius && through < distance[j]) {
        distance[j] = through;
        queue.emplace(through, j);
      }
    }
  }
  std::sort(disc.begin(), disc.end());
  return disc;
}

}  // namespace grabcut3d
