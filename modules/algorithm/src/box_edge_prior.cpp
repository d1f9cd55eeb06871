#include "grabcut3d/algorithm/box_edge_prior.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/graph_components.h"

namespace grabcut3d {

namespace {
// surfaceCrossingTheBox's seed ratio in the segmentation: a region must meet the frustum along
// at least half the side of a square patch of its size.
constexpr double kSeedRatio = 0.5;
}  // namespace

std::vector<std::uint8_t> surfaceCrossingTheBox(const SurfaceGraph& graph,
                                                const EdgeWeights& weights,
                                                const NodeMask& box_foreground,
                                                const NodeMask& labels, double max_distance,
                                                double min_seed_ratio) {
  const std::int32_t n = graph.numNodes();
  if (labels.size() != static_cast<std::size_t>(n) || box_foreground.size() != labels.size() ||
      weights.distance.size() != graph.neighbors.size()) {
    throw Error("box edge prior: " + std::to_string(labels.size()) + " labels, " +
                std::to_string(box_foreground.size()) + " foreground flags and " +
                std::to_string(weights.distance.size()) + " link distances for " +
                std::to_string(n) + " nodes and " + std::to_string(graph.neighbors.size()) +
                " links");
  }
  // The band: the cut leaves the strip of a neighbour next to the frustum's side as background
  // (its data term is small there), so the flood enters the box through the background-labelled
  // nodes that go on smoothly from the hard background, and reaches the neighbour's object part
  // behind them. Not through object nodes: a flood across the object would come out on its far
  // side and enter it again from there.
  auto smooth = [&](std::int64_t k) { return weights.distance[k] <= max_distance; };
  std::vector<std::uint8_t> band(n, 0);
  std::vector<std::int32_t> queue;
  auto outside = [&](std::int32_t j) { return !box_foreground[j] || band[j]; };
  for (std::int32_t i = 0; i < n; ++i) {
    if (!box_foreground[i] || labels[i]) continue;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      if (!box_foreground[graph.neighbors[k]] && smooth(k)) {
        band[i] = 1;
        queue.push_back(i);
        break;
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t i = queue[head];
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      if (box_foreground[j] && !labels[j] && !band[j] && smooth(k)) band[j] = 1, queue.push_back(j);
    }
  }
  // The object regions entered from there, each with its entries: the object nodes with a
  // smooth link to the hard background or the band. A surface the box edge cuts is entered
  // along a line, so its entries number about the square root of its nodes (a square patch
  // entered on one side); a region entered through a few stray links (a crease of the target
  // that noise or the mesher rounded off at one place) is not such a surface.
  auto entered = [&](std::int32_t i) {
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      if (smooth(k) && outside(graph.neighbors[k])) return true;
    return false;
  };
  std::vector<std::int32_t> region_of;
  const std::int32_t regions = labelComponents(
      graph, labels, region_of, [&](std::int32_t, std::int64_t k) { return smooth(k); });
  std::vector<std::int64_t> entries(regions, 0), nodes(regions, 0);
  for (std::int32_t i = 0; i < n; ++i) {
    if (region_of[i] < 0) continue;
    ++nodes[region_of[i]];
    entries[region_of[i]] += entered(i);
  }
  std::vector<std::uint8_t> crossing(n, 0);
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int32_t r = region_of[i];
    crossing[i] = r >= 0 && entries[r] > 0 &&
                  static_cast<double>(entries[r]) >=
                      min_seed_ratio * std::sqrt(static_cast<double>(nodes[r]));
  }
  return crossing;
}

Eigen::Vector2d boxExtent(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<std::uint8_t>& flags, const BoxPrompt& box) {
  if (flags.size() != points.size())
    throw Error("box span: " + std::to_string(flags.size()) + " flags for " +
                std::to_string(points.size()) + " points");
  const PixelRect& rect = box.rect;
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
  double v_min = u_min, v_max = -u_min;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!flags[i]) continue;
    const Eigen::Vector3d c = box.camera.toCamera(points[i]);
    if (!(c.z() > 0.0)) continue;
    const Eigen::Vector2d pixel = box.camera.project(c);
    const double u = std::clamp(pixel.x(), rect.u_min, rect.u_max);
    const double v = std::clamp(pixel.y(), rect.v_min, rect.v_max);
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
    v_min = std::min(v_min, v), v_max = std::max(v_max, v);
  }
  if (!(u_max >= u_min)) return Eigen::Vector2d::Zero();
  // A rectangle one pixel wide spans its own point: extents count the pixel itself.
  return {u_max - u_min + 1.0, v_max - v_min + 1.0};
}

double boxSpan(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint8_t>& flags,
               const std::vector<BoxPrompt>& boxes) {
  if (flags.size() != points.size())
    throw Error("box span: " + std::to_string(flags.size()) + " flags for " +
                std::to_string(points.size()) + " points");
  double span = 1.0;
  for (const BoxPrompt& box : boxes) {
    const Eigen::Vector2d extent = boxExtent(points, flags, box);
    const double width = box.rect.u_max - box.rect.u_min + 1.0,
                 height = box.rect.v_max - box.rect.v_min + 1.0;
    span = std::min({span, extent.x() / width, extent.y() / height});
  }
  return span;
}

std::vector<std::uint8_t> dropSurfaceCrossingTheBox(
    const SurfaceGraph& graph, const EdgeWeights& weights, const NodeMask& box_foreground,
    const NodeMask& labels, const std::vector<BoxPrompt>& boxes, double max_distance,
    double min_span, const std::vector<std::int32_t>& always_keep) {
  for (std::int32_t i : always_keep)
    if (i < 0 || i >= graph.numNodes())
      throw Error("box edge prior: node " + std::to_string(i) + " to keep");
  const std::vector<std::uint8_t> crossing =
      surfaceCrossingTheBox(graph, weights, box_foreground, labels, max_distance, kSeedRatio);
  if (std::none_of(crossing.begin(), crossing.end(), [](std::uint8_t c) { return c != 0; }))
    return labels;
  for (std::int32_t i : always_keep)
    if (crossing[i]) return labels;
  std::vector<std::uint8_t> rest(labels);
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (crossing[i]) rest[i] = 0;
  return boxSpan(graph.positions, rest, boxes) >= min_span ? rest : labels;
}

BoxEdgePrior::BoxEdgePrior(const SurfaceGraph& graph, const EdgeWeights& weights, NodeMask inside,
                           const std::vector<BoxPrompt>& boxes,
                           const Parameters::BoxEdge& parameters,
                           std::vector<std::int32_t> always_keep)
    : graph_(graph),
      weights_(weights),
      inside_(std::move(inside)),
      boxes_(boxes),
      parameters_(parameters),
      always_keep_(std::move(always_keep)),
      active_(parameters.max_distance > 0.0 && !boxes.empty()) {}

NodeMask BoxEdgePrior::apply(NodeMask labels) const {
  if (!active_) return labels;
  return dropSurfaceCrossingTheBox(graph_, weights_, inside_, labels, boxes_,
                                   parameters_.max_distance, parameters_.min_span, always_keep_);
}

}  // namespace grabcut3d
