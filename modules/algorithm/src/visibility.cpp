#include "grabcut3d/algorithm/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

void checkCandidates(const std::vector<Eigen::Vector3d>& points,
                     const std::vector<std::uint8_t>& candidates, double points_per_cell) {
  if (candidates.size() != points.size()) {
    throw Error("visibility: " + std::to_string(candidates.size()) + " candidate flags for " +
                std::to_string(points.size()) + " points");
  }
  if (!(points_per_cell > 0.0)) throw Error("visibility: points_per_cell must be > 0");
}

// What one box's camera sees of the candidates: each one's depth and the nearest candidate
// depth in its cell of the box's depth buffer (infinity for candidates outside the box).
struct DepthBuffer {
  std::vector<double> depth;
  std::vector<double> nearest;  // per point: its cell's nearest depth
  std::size_t in_box = 0;
  std::vector<double> cells;           // per cell: its nearest depth; columns x rows, row-major
  std::int64_t columns = 0, rows = 0;  // of the cells
  std::vector<std::int64_t> cell_of;   // per point: its cell, -1 outside the box

  // Per point: the farthest of the nearest depths of the non-empty cells around its own (3 x 3),
  // so that a point is covered all around when it lies more than that behind.
  std::vector<double> coveredAround() const {
    std::vector<double> around(cells.size(), std::numeric_limits<double>::infinity());
    for (std::int64_t v = 0; v < rows; ++v)
      for (std::int64_t u = 0; u < columns; ++u) {
        double farthest = -std::numeric_limits<double>::infinity();
        for (std::int64_t y = std::max<std::int64_t>(0, v - 1); y <= std::min(rows - 1, v + 1); ++y)
          for (std::int64_t x = std::max<std::int64_t>(0, u - 1); x <= std::min(columns - 1, u + 1);
               ++x)
            if (std::isfinite(cells[y * columns + x]))
              farthest = std::max(farthest, cells[y * columns + x]);
        around[v * columns + u] = farthest;
      }
    std::vector<double> per_point(cell_of.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < cell_of.size(); ++i)
      if (cell_of[i] >= 0) per_point[i] = around[cell_of[i]];
    return per_point;
  }
};

DepthBuffer depthBuffer(const std::vector<Eigen::Vector3d>& points,
                        const std::vector<std::uint8_t>& candidates, const BoxPrompt& box,
                        double points_per_cell) {
  const std::size_t n = points.size();
  constexpr double kNone = std::numeric_limits<double>::infinity();
  DepthBuffer buffer;
  buffer.depth.assign(n, kNone);
  buffer.nearest.assign(n, kNone);
  std::vector<Eigen::Vector2d> pixel(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!candidates[i]) continue;
    const Eigen::Vector3d c = box.camera.toCamera(points[i]);
    if (!(c.z() > 0.0)) continue;
    pixel[i] = box.camera.project(c);
    if (!box.rect.contains(pixel[i])) continue;
    buffer.depth[i] = c.z();
    ++buffer.in_box;
  }
  if (buffer.in_box == 0) return buffer;
  const double width = box.rect.u_max - box.rect.u_min + 1.0,
               height = box.rect.v_max - box.rect.v_min + 1.0;
  const double side = std::max(
      1e-6, std::sqrt(width * height * points_per_cell / static_cast<double>(buffer.in_box)));
  const auto columns = static_cast<std::int64_t>(std::ceil(width / side)),
             rows = static_cast<std::int64_t>(std::ceil(height / side));
  std::vector<double>& nearest = buffer.cells;
  nearest.assign(static_cast<std::size_t>(columns * rows), kNone);
  std::vector<std::int64_t>& cell_of = buffer.cell_of;
  cell_of.assign(n, -1);
  buffer.columns = columns, buffer.rows = rows;
  for (std::size_t i = 0; i < n; ++i) {
    if (buffer.depth[i] == kNone) continue;
    const auto u = std::clamp<std::int64_t>(
        static_cast<std::int64_t>((pixel[i].x() - box.rect.u_min) / side), 0, columns - 1);
    const auto v = std::clamp<std::int64_t>(
        static_cast<std::int64_t>((pixel[i].y() - box.rect.v_min) / side), 0, rows - 1);
    cell_of[i] = v * columns + u;
    nearest[cell_of[i]] = std::min(nearest[cell_of[i]], buffer.depth[i]);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (cell_of[i] >= 0) buffer.nearest[i] = nearest[cell_of[i]];
  return buffer;
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

std::vector<std::vector<std::uint8_t>> visibleInEachBox(const std::vector<Eigen::Vector3d>& points,
                                                        const std::vector<std::uint8_t>& candidates,
                                                        const std::vector<BoxPrompt>& boxes,
                                                        double thickness, double points_per_cell) {
  checkCandidates(points, candidates, points_per_cell);
  if (!(thickness >= 0.0)) throw Error("visibility: thickness must be >= 0");
  std::vector<std::vector<std::uint8_t>> seen;
  for (const BoxPrompt& box : boxes) {
    const DepthBuffer buffer = depthBuffer(points, candidates, box, points_per_cell);
    std::vector<std::uint8_t>& visible = seen.emplace_back(points.size(), 0);
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::isfinite(buffer.depth[i]) && buffer.depth[i] <= buffer.nearest[i] + thickness)
        visible[i] = 1;
  }
  return seen;
}

std::vector<std::uint8_t> visibleInBoxes(const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<std::uint8_t>& candidates,
                                         const std::vector<BoxPrompt>& boxes, double thickness,
                                         double points_per_cell) {
  std::vector<std::uint8_t> visible(points.size(), 0);
  for (const std::vector<std::uint8_t>& in_box :
       visibleInEachBox(points, candidates, boxes, thickness, points_per_cell))
    for (std::size_t i = 0; i < points.size(); ++i) visible[i] |= in_box[i];
  return visible;
}

double boxSizeAtDepth(const BoxPrompt& box, double depth) {
  const double width = box.rect.u_max - box.rect.u_min + 1.0,
               height = box.rect.v_max - box.rect.v_min + 1.0;
  return depth * std::max(width / box.camera.fx, height / box.camera.fy);
}

namespace {

// The candidates a box's depth buffer places farther than `reach` box sizes behind the median
// depth of the surface it sees and, with a `hidden_thickness`, also more than that behind the
// surface of every cell around theirs: each is cleared in `kept`. Hidden needs the
// cells around because a cell on a silhouette holds both sides of it (in a depth frame seen
// from its own sensor, the single cell hid the far side of every edge).
void limitDepth(const std::vector<Eigen::Vector3d>& points,
                const std::vector<std::uint8_t>& candidates, const BoxPrompt& box, double reach,
                std::optional<double> hidden_thickness, double points_per_cell,
                std::vector<std::uint8_t>& kept) {
  const DepthBuffer buffer = depthBuffer(points, candidates, box, points_per_cell);
  if (buffer.in_box == 0) return;
  std::vector<double> seen;  // the depths of the surface the box's camera sees
  seen.reserve(buffer.in_box);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::isfinite(buffer.depth[i]) && buffer.depth[i] == buffer.nearest[i])
      seen.push_back(buffer.depth[i]);
  const double seen_depth = median(std::move(seen));
  const double far = seen_depth + reach * boxSizeAtDepth(box, seen_depth);
  const std::vector<double> covered =
      hidden_thickness ? buffer.coveredAround() : std::vector<double>();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (kept[i] && std::isfinite(buffer.depth[i]) && buffer.depth[i] > far &&
        (!hidden_thickness || buffer.depth[i] > covered[i] + *hidden_thickness))
      kept[i] = 0;
}

}  // namespace

std::vector<std::uint8_t> withinDepthReach(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::uint8_t>& candidates,
                                           const std::vector<BoxPrompt>& boxes, double reach,
                                           double points_per_cell) {
  checkCandidates(points, candidates, points_per_cell);
  if (!(reach > 0.0)) throw Error("visibility: the depth reach must be > 0");
  std::vector<std::uint8_t> kept = candidates;
  for (const BoxPrompt& box : boxes)
    limitDepth(points, candidates, box, reach, std::nullopt, points_per_cell, kept);
  return kept;
}

std::vector<std::uint8_t> withinHiddenReach(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<std::uint8_t>& candidates,
                                            const std::vector<BoxPrompt>& boxes, double reach,
                                            double thickness, double points_per_cell) {
  checkCandidates(points, candidates, points_per_cell);
  if (!(reach > 0.0)) throw Error("visibility: the hidden reach must be > 0");
  if (!(thickness >= 0.0)) throw Error("visibility: thickness must be >= 0");
  std::vector<std::uint8_t> kept = candidates;
  for (const BoxPrompt& box : boxes)
    limitDepth(points, candidates, box, reach, thickness, points_per_cell, kept);
  return kept;
}

std::vector<double> visibilityFactors(
    const std::vector<std::vector<std::uint8_t>>& seen_in_each_box, double hidden_weight) {
  std::vector<double> factors;
  if (!(hidden_weight < 1.0) || seen_in_each_box.empty()) return factors;
  factors.assign(seen_in_each_box.front().size(), hidden_weight);
  for (const std::vector<std::uint8_t>& seen : seen_in_each_box)
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (seen[i]) factors[i] = 1.0;
  return factors;
}

std::vector<double> visibilityFactors(const std::vector<Eigen::Vector3d>& points,
                                      const std::vector<std::uint8_t>& foreground,
                                      const std::vector<BoxPrompt>& boxes, double thickness,
                                      double hidden_weight) {
  if (!(hidden_weight < 1.0) || boxes.empty()) return {};
  return visibilityFactors(visibleInEachBox(points, foreground, boxes, thickness), hidden_weight);
}

}  // namespace grabcut3d
