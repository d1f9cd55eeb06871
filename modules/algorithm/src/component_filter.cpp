#include "grabcut3d/algorithm/component_filter.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/graph_components.h"

namespace grabcut3d {

namespace {

// The kept nodes bucketed in cubes of side `radius`: a node within radius of a point lies in
// one of the 27 cubes around the point's cube. (The core needs only Eigen: no kd-tree here.)
class NearbyNodes {
 public:
  NearbyNodes(const std::vector<Eigen::Vector3d>& positions, double radius)
      : positions_(positions), radius_(radius) {}

  void add(std::int32_t node) { cells_[key(cell(positions_[node]))].push_back(node); }

  bool anyWithin(const Eigen::Vector3d& p) const {
    const Eigen::Vector3i c = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (std::int32_t node : it->second)
            if ((positions_[node] - p).squaredNorm() <= radius_ * radius_) return true;
        }
    return false;
  }

 private:
  Eigen::Vector3i cell(const Eigen::Vector3d& p) const {
    // Clamped: far-off cells share a bucket (more distance checks), never an overflowing cast.
    constexpr double kLimit = 1 << 30;
    if (!p.allFinite()) return Eigen::Vector3i::Zero();
    return (p / radius_).array().floor().max(-kLimit).min(kLimit).cast<int>();
  }
  static std::uint64_t key(const Eigen::Vector3i& c) {
    const auto field = [](int v) { return static_cast<std::uint64_t>(v & 0x1fffff); };
    return field(c.x()) | field(c.y()) << 21 | field(c.z()) << 42;
  }

  const std::vector<Eigen::Vector3d>& positions_;
  double radius_;
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> cells_;
};

}  // namespace

std::vector<std::uint8_t> keepLargestComponent(const SurfaceGraph& graph, const NodeMask& labels,
                                               const std::vector<double>& weight,
                                               double hole_bridge,
                                               const std::vector<std::int32_t>& always_keep,
                                               const OcclusionJoin& occlusion) {
  const std::int32_t n = graph.numNodes();
  const std::vector<double>& node_weight = weight.empty() ? graph.areas : weight;
  if (labels.size() != static_cast<std::size_t>(n) || node_weight.size() != labels.size()) {
    throw Error("component filter: " + std::to_string(labels.size()) + " labels for " +
                std::to_string(n) + " nodes");
  }
  if (!(hole_bridge >= 0.0) || !std::isfinite(hole_bridge)) {
    throw Error("component filter: hole_bridge = " + std::to_string(hole_bridge) +
                ": expected a finite length >= 0");
  }
  std::vector<std::int32_t> part;
  const std::int32_t parts = labelComponents(graph, labels, part);
  std::vector<double> part_weight(parts, 0.0);
  for (std::int32_t i = 0; i < n; ++i)
    if (part[i] >= 0) part_weight[part[i]] += node_weight[i];
  std::vector<std::uint8_t> kept(n, 0);
  if (parts == 0) return kept;
  // Parts joined across an occluder are one object: they are weighed, kept and bridged as one.
  const std::vector<std::int32_t> group = occlusion.groups(part, parts, part_weight);
  std::vector<double> group_weight(parts, 0.0);
  std::vector<std::vector<std::int32_t>> members(parts);
  for (std::int32_t p = 0; p < parts; ++p) {
    group_weight[group[p]] += part_weight[p];
    members[group[p]].push_back(p);
  }
  // Parts by decreasing weight of their group, then their own; ties to the part holding the
  // smallest node (lower id).
  std::vector<std::int32_t> order(parts);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    if (group_weight[group[a]] != group_weight[group[b]])
      return group_weight[group[a]] > group_weight[group[b]];
    return part_weight[a] > part_weight[b];
  });
  std::vector<std::uint8_t> keep_part(parts, 0);
  std::vector<std::int32_t> newly_kept;
  const auto keep = [&](std::int32_t p) {
    for (std::int32_t q : members[group[p]])
      if (!keep_part[q]) keep_part[q] = 1, newly_kept.push_back(q);
  };
  keep(order.front());
  for (std::int32_t i : always_keep) {
    if (i < 0 || i >= n) throw Error("component filter: node " + std::to_string(i) + " to keep");
    if (part[i] >= 0) keep(part[i]);
  }

  if (hole_bridge > 0.0 && parts > 1) {
    std::vector<std::int32_t> piece;  // the graph's own connected pieces, labels ignored
    const std::int32_t pieces = labelComponents(graph, std::vector<std::uint8_t>(n, 1), piece);
    // Only border nodes face a hole: a part is bridged by them, and only to them.
    std::vector<std::int32_t> piece_of(parts, -1);
    std::vector<std::vector<std::int32_t>> border_of(parts);
    for (std::int32_t i = 0; i < n; ++i) {
      if (part[i] < 0) continue;
      piece_of[part[i]] = piece[i];
      if (graph.degree(i) < 3) border_of[part[i]].push_back(i);
    }
    NearbyNodes nearby(graph.positions, hole_bridge);
    // Each other piece offers its heaviest part, which is kept once it comes near a kept one.
    std::vector<std::int32_t> candidates;
    std::vector<std::uint8_t> piece_offered(pieces, 0);
    const auto add_newly_kept = [&]() {
      for (std::int32_t p : newly_kept) {
        for (std::int32_t i : border_of[p]) nearby.add(i);
        piece_offered[piece_of[p]] = 1;
      }
      newly_kept.clear();
    };
    add_newly_kept();
    for (std::int32_t p : order) {
      std::uint8_t& offered = piece_offered[piece_of[p]];
      if (!offered) candidates.push_back(p), offered = 1;
    }
    for (bool grew = true; grew;) {
      grew = false;
      for (std::int32_t p : candidates) {
        if (keep_part[p]) continue;
        const bool close =
            std::any_of(border_of[p].begin(), border_of[p].end(),
                        [&](std::int32_t i) { return nearby.anyWithin(graph.positions[i]); });
        if (!close) continue;
        keep(p), grew = true;
        add_newly_kept();
      }
    }
  }
  for (std::int32_t i = 0; i < n; ++i) kept[i] = part[i] >= 0 && keep_part[part[i]];
  return kept;
}

ComponentFilter::ComponentFilter(const SurfaceGraph& graph,
                                 const Parameters::ComponentFilter& parameters, double link_length,
                                 std::vector<double> visibility,
                                 std::vector<std::int32_t> always_keep, OcclusionJoin occlusion)
    : graph_(graph),
      enabled_(parameters.enabled),
      hole_bridge_(parameters.hole_bridge_links * link_length),
      visibility_(std::move(visibility)),
      always_keep_(std::move(always_keep)),
      occlusion_(std::move(occlusion)) {}

NodeMask ComponentFilter::apply(const NodeMask& labels, const DataTerm& data,
                                const ColourTerm& colour) const {
  if (!enabled_) return labels;
  std::vector<double> part_weight = data.background_cost;
  for (std::int32_t i = 0; colour.active() && i < graph_.numNodes(); ++i)
    part_weight[i] += std::max(colour.excess(i), 0.0);
  for (std::size_t i = 0; i < visibility_.size(); ++i) part_weight[i] *= visibility_[i];
  return keepLargestComponent(graph_, labels, part_weight, hole_bridge_, always_keep_, occlusion_);
}

}  // namespace grabcut3d
