#include "grabcut3d/click_simulation.h"

#include <string>

#include "grabcut3d/error.h"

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
  std::vector<std::int32_t> region(n, -1), queue, best_nodes;
  SimulatedClick best;
  std::int32_t count = 0;
  for (std::int32_t seed = 0; seed < n; ++seed) {
    if (!kind[seed] || region[seed] >= 0) continue;
    region[seed] = count;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::int32_t i = queue[head];
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const std::int32_t j = graph.neighbors[k];
        if (kind[j] == kind[seed] && region[j] < 0) region[j] = count, queue.push_back(j);
      }
    }
    if (static_cast<std::int64_t>(queue.size()) > best.region_nodes) {
      best.region_nodes = static_cast<std::int64_t>(queue.size());
      best.object = kind[seed] == 2;
      best_nodes = queue;
    }
    ++count;
  }
  if (best_nodes.empty()) return best;
  // Hops from the boundary: a breadth-first search from every boundary node at once.
  const std::int32_t id = region[best_nodes.front()];
  std::vector<std::int32_t> hops(n, -1);
  queue.clear();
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
