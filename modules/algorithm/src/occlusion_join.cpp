#include "grabcut3d/algorithm/occlusion_join.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::int32_t findRoot(std::vector<std::int32_t>& parent, std::int32_t p) {
  while (parent[p] != p) p = parent[p] = parent[parent[p]];
  return p;
}

}  // namespace

OcclusionJoin::OcclusionJoin(const std::vector<Eigen::Vector3d>& points,
                             const NodeMask& box_foreground, const std::vector<BoxPrompt>& boxes,
                             double margin, double continuity, double points_per_cell)
    : margin_(margin), continuity_(continuity) {
  if (box_foreground.size() != points.size())
    throw Error("occlusion join: " + std::to_string(box_foreground.size()) + " flags for " +
                std::to_string(points.size()) + " points");
  if (!(margin > 0.0) || !std::isfinite(margin) || !(continuity >= 0.0) || !(points_per_cell > 0))
    throw Error("occlusion join: expected margin > 0, continuity >= 0, points_per_cell > 0");
  for (const BoxPrompt& box : boxes) {
    Grid g = grid(points, box_foreground, box, points_per_cell);
    if (!g.front.empty()) grids_.push_back(std::move(g));
  }
}

OcclusionJoin::Grid OcclusionJoin::grid(const std::vector<Eigen::Vector3d>& points,
                                        const NodeMask& box_foreground, const BoxPrompt& box,
                                        double points_per_cell) const {
  std::vector<std::pair<std::int32_t, Eigen::Vector3d>> seen;  // node, (u, v, depth)
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!box_foreground[i]) continue;
    const Eigen::Vector3d c = box.camera.toCamera(points[i]);
    if (!(c.z() > 0.0)) continue;
    const Eigen::Vector2d pixel = box.camera.project(c);
    if (box.rect.contains(pixel))
      seen.emplace_back(static_cast<std::int32_t>(i), Eigen::Vector3d(pixel.x(), pixel.y(), c.z()));
  }
  Grid g;
  if (seen.empty()) return g;
  const double width = box.rect.u_max - box.rect.u_min + 1.0,
               height = box.rect.v_max - box.rect.v_min + 1.0;
  const double side = std::max(
      1e-6, std::sqrt(width * height * points_per_cell / static_cast<double>(seen.size())));
  g.columns = static_cast<std::int32_t>(std::ceil(width / side));
  g.rows = static_cast<std::int32_t>(std::ceil(height / side));
  g.front.assign(static_cast<std::size_t>(g.columns) * g.rows, -1);
  g.depth.assign(g.front.size(), kInfinity);
  std::vector<double> deepest(g.front.size(), -kInfinity);
  for (const auto& [node, uvz] : seen) {
    const auto u =
        std::clamp(static_cast<std::int32_t>((uvz.x() - box.rect.u_min) / side), 0, g.columns - 1);
    const auto v =
        std::clamp(static_cast<std::int32_t>((uvz.y() - box.rect.v_min) / side), 0, g.rows - 1);
    const std::size_t cell = static_cast<std::size_t>(v) * g.columns + u;
    if (uvz.z() < g.depth[cell]) g.depth[cell] = uvz.z(), g.front[cell] = node;
    deepest[cell] = std::max(deepest[cell], uvz.z());
  }
  g.hides.resize(g.front.size());
  for (std::size_t c = 0; c < g.front.size(); ++c) g.hides[c] = deepest[c] <= g.depth[c] + margin_;
  return g;
}

std::vector<std::int32_t> OcclusionJoin::groups(const std::vector<std::int32_t>& part,
                                                std::int32_t parts,
                                                const std::vector<double>& part_weight,
                                                double min_weight_ratio,
                                                std::int32_t max_sources) const {
  if (part_weight.size() != static_cast<std::size_t>(parts))
    throw Error("occlusion join: " + std::to_string(part_weight.size()) + " weights for " +
                std::to_string(parts) + " parts");
  std::vector<std::int32_t> parent(parts);
  std::iota(parent.begin(), parent.end(), 0);
  if (!active() || parts < 2) return parent;
  const double heaviest = *std::max_element(part_weight.begin(), part_weight.end());
  std::vector<std::uint8_t> takes_part(parts, 0);
  for (std::int32_t p = 0; p < parts; ++p)
    takes_part[p] = part_weight[p] >= min_weight_ratio * heaviest && part_weight[p] > 0.0;
  std::vector<std::int32_t> sources;
  for (std::int32_t p = 0; p < parts; ++p)
    if (takes_part[p]) sources.push_back(p);
  std::stable_sort(sources.begin(), sources.end(),
                   [&](std::int32_t a, std::int32_t b) { return part_weight[a] > part_weight[b]; });
  if (static_cast<std::int32_t>(sources.size()) > max_sources) sources.resize(max_sources);

  for (const Grid& g : grids_) {
    const std::size_t cells = g.front.size();
    std::vector<std::int32_t> cell_part(cells, -1);
    for (std::size_t c = 0; c < cells; ++c)
      if (g.front[c] >= 0) cell_part[c] = part[g.front[c]];
    std::vector<std::int32_t> visited_by(cells, -1);
    std::vector<double> start_depth(cells), occluder_depth(cells);
    std::deque<std::int32_t> queue;
    for (std::int32_t source : sources) {
      for (std::size_t c = 0; c < cells; ++c) {
        if (cell_part[c] != source) continue;
        visited_by[c] = source, start_depth[c] = g.depth[c], occluder_depth[c] = kInfinity;
        queue.push_back(static_cast<std::int32_t>(c));
      }
      while (!queue.empty()) {
        const std::int32_t c = queue.front();
        queue.pop_front();
        const std::int32_t u = c % g.columns, v = c / g.columns;
        const std::int32_t next[4] = {u > 0 ? c - 1 : -1, u + 1 < g.columns ? c + 1 : -1,
                                      v > 0 ? c - g.columns : -1,
                                      v + 1 < g.rows ? c + g.columns : -1};
        for (std::int32_t d : next) {
          if (d < 0 || visited_by[d] == source) continue;
          const std::int32_t q = cell_part[d];
          if (q == source) continue;
          if (q >= 0) {  // another object part: joined when an occluder covers the way there
            if (takes_part[q] && occluder_depth[c] < g.depth[d] - margin_ &&
                std::abs(g.depth[d] - start_depth[c]) <= continuity_)
              parent[findRoot(parent, q)] = findRoot(parent, source);
            continue;
          }
          const bool empty = g.front[d] < 0;
          if (!empty && !(g.depth[d] < start_depth[c] - margin_)) continue;
          visited_by[d] = source, start_depth[d] = start_depth[c];
          occluder_depth[d] =
              empty || !g.hides[d] ? occluder_depth[c] : std::min(occluder_depth[c], g.depth[d]);
          queue.push_back(d);
        }
      }
    }
  }
  std::vector<std::int32_t> group(parts);
  for (std::int32_t p = 0; p < parts; ++p) group[p] = findRoot(parent, p);
  // The smallest id of each group names it: independent of the order of the unions.
  std::vector<std::int32_t> smallest(parts, std::numeric_limits<std::int32_t>::max());
  for (std::int32_t p = 0; p < parts; ++p) smallest[group[p]] = std::min(smallest[group[p]], p);
  for (std::int32_t p = 0; p < parts; ++p) group[p] = smallest[group[p]];
  return group;
}

}  // namespace grabcut3d
