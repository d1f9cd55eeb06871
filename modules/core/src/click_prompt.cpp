#include "grabcut3d/click_prompt.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "grabcut3d/error.h"
#include "mesh_view_access.h"
#include "polygon_geometry.h"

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

std::vector<std::int32_t> geodesicDisc(const SurfaceGraph& graph, std::int32_t centre,
                                       double radius, const std::vector<std::uint8_t>& crossable) {
  const std::int32_t n = graph.numNodes();
  if (!crossable.empty() && crossable.size() != graph.neighbors.size()) {
    throw Error("geodesic disc: " + std::to_string(crossable.size()) + " link flags for " +
                std::to_string(graph.neighbors.size()) + " links");
  }
  if (centre < 0 || centre >= n) {
    throw Error("geodesic disc: node " + std::to_string(centre) + " of a graph of " +
                std::to_string(n) + " nodes");
  }
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<std::int32_t> disc;
  distance[centre] = 0.0;
  queue.emplace(0.0, centre);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    disc.push_back(i);
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      if (!crossable.empty() && !crossable[k]) continue;
      const std::int32_t j = graph.neighbors[k];
      const double through = d + graph.geodesic[k];
      if (through <= radius && through < distance[j]) {
        distance[j] = through;
        queue.emplace(through, j);
      }
    }
  }
  std::sort(disc.begin(), disc.end());
  return disc;
}

std::vector<std::int8_t> clickConstraints(const SurfaceGraph& graph,
                                          const std::vector<ClickSeed>& seeds, double radius,
                                          const std::vector<std::uint8_t>& crossable) {
  std::vector<std::int8_t> label(static_cast<std::size_t>(graph.numNodes()), -1);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (seeds[s].node < 0 || seeds[s].node >= graph.numNodes()) {
      throw Error("click " + std::to_string(s) + ": node " + std::to_string(seeds[s].node) +
                  " is not a node of the graph (" + std::to_string(graph.numNodes()) + " nodes)");
    }
  }
  for (const ClickSeed& seed : seeds)
    for (std::int32_t i : geodesicDisc(graph, seed.node, radius, crossable))
      label[i] = seed.object ? 1 : 0;
  for (const ClickSeed& seed : seeds) label[seed.node] = seed.object ? 1 : 0;
  return label;
}

}  // namespace grabcut3d
