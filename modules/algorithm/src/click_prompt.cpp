#include "grabcut3d/algorithm/click_prompt.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/geodesic.h"

namespace grabcut3d {

void validateClick(const Click& click, std::size_t index) {
  const std::string where = "click " + std::to_string(index) + ": ";
  validateCamera(click.camera, where);
  if (!click.pixel.allFinite()) throw Error(where + "pixel has a non-finite coordinate");
  if (click.pixel.x() < 0 || click.pixel.y() < 0 || click.pixel.x() > click.camera.width ||
      click.pixel.y() > click.camera.height) {
    throw Error(where + "pixel (" + std::to_string(click.pixel.x()) + ", " +
                std::to_string(click.pixel.y()) + ") lies outside the " +
                std::to_string(click.camera.width) + " x " + std::to_string(click.camera.height) +
                " image");
  }
}

NodeConstraints clickConstraints(const SurfaceGraph& graph, const std::vector<ClickSeed>& seeds,
                                 double radius, const std::vector<std::uint8_t>& crossable) {
  NodeConstraints label(static_cast<std::size_t>(graph.numNodes()), Constraint::Free);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (seeds[s].node < 0 || seeds[s].node >= graph.numNodes()) {
      throw Error("click " + std::to_string(s) + ": node " + std::to_string(seeds[s].node) +
                  " is not a node of the graph (" + std::to_string(graph.numNodes()) + " nodes)");
    }
  }
  for (const ClickSeed& seed : seeds)
    for (std::int32_t i : geodesicDisc(graph, seed.node, radius, crossable))
      label[i] = seed.object ? Constraint::Object : Constraint::Background;
  for (const ClickSeed& seed : seeds)
    label[seed.node] = seed.object ? Constraint::Object : Constraint::Background;
  return label;
}

ClickConstraints::ClickConstraints(const SurfaceGraph& graph, const EdgeWeights& weights,
                                   const std::vector<ClickSeed>& seeds, double link_length,
                                   const Parameters::Clicks& parameters)
    : background_reach_(parameters.background_reach) {
  if (seeds.empty()) return;
  std::vector<std::uint8_t> crossable(graph.neighbors.size());
  for (std::size_t k = 0; k < crossable.size(); ++k)
    crossable[k] = weights.distance[k] <= parameters.disc_max_distance;
  per_node_ = clickConstraints(graph, seeds, parameters.radius_links * link_length, crossable);
  // The filter keeps the parts of the clicked faces themselves; a disc that spills over an
  // edge of the object onto a pocket of floor must not keep that pocket.
  for (const ClickSeed& seed : seeds)
    if (per_node_[seed.node] == Constraint::Object) object_nodes_.push_back(seed.node);
}

NodeMask ClickConstraints::constrain(NodeMask mask) const {
  for (std::size_t i = 0; i < per_node_.size(); ++i)
    if (per_node_[i] != Constraint::Free) mask[i] = per_node_[i] == Constraint::Object ? 1 : 0;
  return mask;
}

NodeMask ClickConstraints::withObjectDiscs(NodeMask mask) const {
  for (std::size_t i = 0; i < per_node_.size(); ++i)
    if (per_node_[i] == Constraint::Object) mask[i] = 1;
  return mask;
}

void ClickConstraints::apply(NodeMask& labels) const {
  labels = constrain(std::move(labels));
}

void ClickConstraints::addBackgroundEvidence(const SurfaceGraph& graph, const EdgeWeights& weights,
                                             const NodeMask& foreground, DataTerm& data) const {
  if (per_node_.empty() || !(background_reach_ > 0.0) || !(data.mean_path_distance > 0.0)) return;
  const std::int32_t n = graph.numNodes();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::int32_t i = 0; i < n; ++i)
    if (per_node_[i] == Constraint::Background) distance[i] = 0.0, queue.emplace(0.0, i);
  if (queue.empty()) return;
  const double reach = background_reach_ * data.mean_path_distance;
  data.object_cost.assign(n, 0.0);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    if (foreground[i]) data.object_cost[i] = std::exp(-d / reach);
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      const double through = d + weights.distance[k];
      // Beyond 20 reaches the evidence is below 1e-8: not worth the search.
      if ((foreground[j] || per_node_[j] == Constraint::Background) && through < distance[j] &&
          through < 20.0 * reach) {
        distance[j] = through;
        queue.emplace(through, j);
      }
    }
  }
}

}  // namespace grabcut3d
