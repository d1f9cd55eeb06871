#include "grabcut3d/algorithm/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

std::vector<std::uint8_t> visibleInBoxes(const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<std::uint8_t>& candidates,
                                         const std::vector<BoxPrompt>& boxes, double thickness,
                                         double points_per_cell) {
  if (candidates.size() != points.size()) {
    throw Error("visibility: " + std::to_string(candidates.size()) + " candidate flags for " +
                std::to_string(points.size()) + " points");
  }
  if (!(thickness >= 0.0) || !(points_per_cell > 0.0)) {
    throw Error("visibility: thickness must be >= 0 and points_per_cell > 0");
  }
  const std::size_t n = points.size();
  std::vector<std::uint8_t> visible(n, 0);
  for (const BoxPrompt& box : boxes) {
    // Cell index of every candidate in front of the camera and inside the rectangle.
    std::vector<std::int64_t> cell_of(n, -1);
    std::vector<double> depth(n, 0.0);
    std::size_t in_box = 0;
    std::vector<Eigen::Vector2d> pixel(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!candidates[i]) continue;
      const Eigen::Vector3d c = box.camera.toCamera(points[i]);
      if (!(c.z() > 0.0)) continue;
      pixel[i] = box.camera.project(c);
      if (!box.rect.contains(pixel[i])) continue;
      depth[i] = c.z();
      cell_of[i] = 0;
      ++in_box;
    }
    if (in_box == 0) continue;
    const double width = box.rect.u_max - box.rect.u_min + 1.0,
                 height = box.rect.v_max - box.rect.v_min + 1.0;
    const double side =
        std::max(1e-6, std::sqrt(width * height * points_per_cell / static_cast<double>(in_box)));
    const auto columns = static_cast<std::int64_t>(std::ceil(width / side)),
               rows = static_cast<std::int64_t>(std::ceil(height / side));
    std::vector<double> nearest(static_cast<std::size_t>(columns * rows),
                                std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
      if (cell_of[i] < 0) continue;
      const auto u = std::clamp<std::int64_t>(
          static_cast<std::int64_t>((pixel[i].x() - box.rect.u_min) / side), 0, columns - 1);
      const auto v = std::clamp<std::int64_t>(
          static_cast<std::int64_t>((pixel[i].y() - box.rect.v_min) / side), 0, rows - 1);
      cell_of[i] = v * columns + u;
      nearest[cell_of[i]] = std::min(nearest[cell_of[i]], depth[i]);
    }
    for (std::size_t i = 0; i < n; ++i)
      if (cell_of[i] >= 0 && depth[i] <= nearest[cell_of[i]] + thickness) visible[i] = 1;
  }
  return visible;
}

std::vector<double> visibilityFactors(const std::vector<Eigen::Vector3d>& points,
                                      const std::vector<std::uint8_t>& foreground,
                                      const std::vector<BoxPrompt>& boxes, double thickness,
                                      double hidden_weight) {
  std::vector<double> factors;
  if (!(hidden_weight < 1.0) || boxes.empty()) return factors;
  const std::vector<std::uint8_t> visible = visibleInBoxes(points, foreground, boxes, thickness);
  factors.resize(visible.size());
  for (std::size_t i = 0; i < visible.size(); ++i) factors[i] = visible[i] ? 1.0 : hidden_weight;
  return factors;
}

}  // namespace grabcut3d
