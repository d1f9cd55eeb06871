// Internal: the geometry of one polygon from its corners, shared by every mesh layout (our flat
// arrays, and meshes read in place), so that a face's centroid is the same number whichever
// layout it was computed from.
#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grabcut3d::detail {

/// Area-weighted centroid of the fan triangulation, Newell normal and area of a polygon of
/// `size` >= 3 corners; `corner(k)` gives corner k (k in [0, size), winding order) in double.
/// A zero-area polygon gets the zero normal and the mean of its corners as centroid.
template <typename Corner>
void polygonGeometry(std::int64_t size, const Corner& corner, Eigen::Vector3d& centroid,
                     Eigen::Vector3d& normal, double& area) {
  const Eigen::Vector3d origin = corner(0);
  if (size == 3) {
    // Triangles, nearly every face: Newell's sum and the fan reduce to one cross product.
    const Eigen::Vector3d a = corner(1) - origin;
    const Eigen::Vector3d b = corner(2) - origin;
    const Eigen::Vector3d cross = a.cross(b);
    const double length = cross.norm();
    area = 0.5 * length;
    normal = length > 0.0 ? Eigen::Vector3d(cross / length) : Eigen::Vector3d::Zero();
    centroid = origin + (a + b) / 3.0;
    return;
  }
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double fan_area = 0.0;
  for (std::int64_t k = 0; k < size; ++k) {
    const Eigen::Vector3d a = corner(k) - origin;
    const std::int64_t next = (k + 1 == size) ? 0 : k + 1;
    const Eigen::Vector3d b = corner(next) - origin;
    newell += a.cross(b);
    mean += a;
    if (k > 0 && next != 0) {
      const double triangle = 0.5 * a.cross(b).norm();
      weighted += triangle * (a + b) / 3.0;
      fan_area += triangle;
    }
  }
  const double length = newell.norm();
  area = 0.5 * length;
  normal = length > 0.0 ? Eigen::Vector3d(newell / length) : Eigen::Vector3d::Zero();
  // A degenerate polygon has no area to weight by: its vertex mean is the natural centre.
  centroid = origin + (fan_area > 0.0 ? Eigen::Vector3d(weighted / fan_area)
                                      : Eigen::Vector3d(mean / double(size)));
}

/// polygonGeometry's centroid alone (the triangle case without the normal, operation for
/// operation, so both give the same bits).
template <typename Corner>
Eigen::Vector3d polygonCentroid(std::int64_t size, const Corner& corner) {
  if (size == 3) {
    const Eigen::Vector3d origin = corner(0);
    const Eigen::Vector3d a = corner(1) - origin;
    const Eigen::Vector3d b = corner(2) - origin;
    return origin + (a + b) / 3.0;
  }
  Eigen::Vector3d centroid, normal;
  double area;
  polygonGeometry(size, corner, centroid, normal, area);
  return centroid;
}

}  // namespace grabcut3d::detail
