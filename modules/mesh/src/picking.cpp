#include "grabcut3d/mesh/picking.h"

#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/detail/polygon_geometry.h"
#include "mesh_view_access.h"

namespace grabcut3d {

namespace {

// Distance t > 0 along the ray (origin o, unit direction d) to triangle (a, b, c), both sides,
// or +infinity (Moller-Trumbore; a ray in the triangle's plane misses it).
double rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  constexpr double kMiss = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  // Relative to the edges' size: a triangle seen exactly edge-on is missed.
  if (!(std::abs(det) > 1e-14 * e1.norm() * e2.norm())) return kMiss;
  const double inverse = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inverse;
  if (u < 0.0 || u > 1.0) return kMiss;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inverse;
  if (v < 0.0 || u + v > 1.0) return kMiss;
  const double t = e2.dot(q) * inverse;
  return t > 0.0 ? t : kMiss;
}

// Calls visit(f, size, corner) for every face of the view with at least 3 corners, all in
// range; corner(k) is corner k's position in double.
template <typename Visit>
void forEachSoundFace(const MeshView& view, Visit&& visit) {
  detail::visitMeshView(view, [&](const auto& points, const auto& faces) {
    for (std::int64_t f = 0; f < view.num_faces; ++f) {
      const std::int64_t size = faces.size(f);
      if (size < 3) continue;
      const auto corners = faces.corners(f);
      bool in_range = true;
      for (std::int64_t k = 0; k < size; ++k)
        in_range = in_range && corners[k] >= 0 && corners[k] < view.num_points;
      if (!in_range) continue;
      visit(f, size, [&](std::int64_t k) -> Eigen::Vector3d {
        return points[corners[k]].template cast<double>();
      });
    }
  });
}

}  // namespace

std::int64_t pickFace(const MeshView& view, const Click& click) {
  const Eigen::Vector3d origin = click.camera.centre();
  const Eigen::Vector3d direction = click.camera.pixelDirection(click.pixel);
  double nearest = std::numeric_limits<double>::infinity();
  std::int64_t hit = -1;
  forEachSoundFace(view, [&](std::int64_t f, std::int64_t size, const auto& corner) {
    const Eigen::Vector3d a = corner(0);
    for (std::int64_t k = 1; k + 1 < size; ++k) {
      const double t = rayTriangle(origin, direction, a, corner(k), corner(k + 1));
      if (t < nearest) nearest = t, hit = f;
    }
  });
  return hit;
}

std::vector<std::int32_t> facesNear(const MeshView& view, const Eigen::Vector3d& point,
                                    double radius) {
  std::vector<std::int32_t> near;
  forEachSoundFace(view, [&](std::int64_t f, std::int64_t size, const auto& corner) {
    if ((detail::polygonCentroid(size, corner) - point).norm() <= radius)
      near.push_back(static_cast<std::int32_t>(f));
  });
  return near;
}

}  // namespace grabcut3d
