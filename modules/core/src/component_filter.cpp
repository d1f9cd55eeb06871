#include "grabcut3d/component_filter.h"

#include "grabcut3d/error.h"

namespace grabcut3d {

std::vector<std::uint8_t> keepLargestComponent(const SurfaceGraph& graph,
                                               const std::vector<std::uint8_t>& labels,
                                               const std::vector<double>& weight) {
  const std::int32_t n = graph.numNodes();
  const std::vector<double>& node_weight = weight.empty() ? graph.areas : weight;
  if (labels.size() != static_cast<std::size_t>(n) || node_weight.size() != labels.size()) {
    throw Error("component filter: " + std::to_string(labels.size()) + " labels for " +
                std::to_string(n) + " nodes");
  }
  std::vector<std::int32_t> component(n, -1);
  std::vector<std::int32_t> queue;
  std::int32_t best = -1, count = 0;
  double best_area = -1.0;
  for (std::int32_t seed = 0; seed < n; ++seed) {
    if (!labels[seed] || component[seed] >= 0) continue;
    const std::int32_t id = count++;
    double area = 0.0;
    component[seed] = id;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::int32_t i = queue[head];
      area += node_weight[i];
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const std::int32_t j = graph.neighbors[k];
        if (labels[j] && component[j] < 0) {
          component[j] = id;
          queue.push_back(j);
        }
      }
    }
    if (area > best_area) best_area = area, best = id;
  }
  std::vector<std::uint8_t> kept(n, 0);
  for (std::int32_t i = 0; i < n; ++i) kept[i] = component[i] == best && best >= 0;
  return kept;
}

}  // namespace grabcut3d
