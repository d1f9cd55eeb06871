#include "grabcut3d/evaluation/click_simulation.h"

#include <algorithm>
#include <string>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/graph_components.h"
#include "grabcut3d/mesh/picking.h"

namespace grabcut3d {

SimulatedClick largestErrorCentre(const SurfaceGraph& graph,
                                  const std::vector<std::uint8_t>& labels,
                                  const std::vector<std::uint8_t>& truth) {
  const std::int32_t n = graph.numNodes();
  if (labels.size() != static_cast<std::size_t>(n) || truth.size() != labels.size()) {
    throw Error("simulated click: " + std::to_string(labels.size()) + " labels and " +
                std::to_string(truth.size()) + " truth flags for " + std::to_string(n) + " nodes");
  }
  // Error kind per node: 0 right, 1 false positive, 2 false negative.
  std::vector<std::uint8_t> kind(n, 0);
  for (std::int32_t i = 0; i < n; ++i)
    if (bool(labels[i]) != bool(truth[i])) kind[i] = labels[i] ? 1 : 2;
  // The wrong regions: connected nodes of one error kind.
  std::vector<std::uint8_t> wrong(n);
  for (std::int32_t i = 0; i < n; ++i) wrong[i] = kind[i] != 0;
  std::vector<std::int32_t> region;
  const std::int32_t regions = labelComponents(
      graph, wrong, region,
      [&](std::int32_t i, std::int64_t k) { return kind[graph.neighbors[k]] == kind[i]; });
  SimulatedClick best;
  if (regions == 0) return best;
  std::vector<std::int64_t> size(regions, 0);
  for (std::int32_t i = 0; i < n; ++i)
    if (region[i] >= 0) ++size[region[i]];
  // The largest; ties to the region holding the smallest node (the lower id).
  const std::int32_t id =
      static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::int32_t> best_nodes, queue;
  for (std::int32_t i = 0; i < n; ++i)
    if (region[i] == id) best_nodes.push_back(i);
  best.region_nodes = size[id];
  best.object = kind[best_nodes.front()] == 2;
  // Hops from the boundary: a breadth-first search from every boundary node at once.
  std::vector<std::int32_t> hops(n, -1);
  for (std::int32_t i : best_nodes) {
    bool boundary = graph.degree(i) < 3;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1] && !boundary; ++k)
      boundary = region[graph.neighbors[k]] != id;
    if (boundary) hops[i] = 0, queue.push_back(i);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t i = queue[head];
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      if (region[j] == id && hops[j] < 0) hops[j] = hops[i] + 1, queue.push_back(j);
    }
  }
  best.node = best_nodes.front();
  std::int32_t farthest = -1;
  for (std::int32_t i : best_nodes) {
    if (hops[i] > farthest || (hops[i] == farthest && i < best.node)) {
      farthest = hops[i];
      best.node = i;
    }
  }
  if (farthest < 0) {  // no boundary at all: the smallest node
    for (std::int32_t i : best_nodes) best.node = std::min(best.node, i);
  }
  return best;
}

std::optional<Click> clickOnNode(const MeshView& view, const SurfaceGraph& graph,
                                 const PinholeCamera& camera, std::int32_t node, bool object) {
  const Eigen::Vector3d c = camera.toCamera(graph.positions.at(static_cast<std::size_t>(node)));
  if (!(c.z() > 0.0)) return std::nullopt;
  Click click;
  click.camera = camera;
  click.pixel = camera.project(c);
  click.object = object;
  if (!(click.pixel.x() >= 0 && click.pixel.y() >= 0 && click.pixel.x() <= camera.width &&
        click.pixel.y() <= camera.height))
    return std::nullopt;
  if (pickFace(view, click) != node) return std::nullopt;
  return click;
}

}  // namespace grabcut3d
