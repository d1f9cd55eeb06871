#include "grabcut3d/algorithm/normal_filter.h"

#include <cmath>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

std::vector<Eigen::Vector3d> filteredNormals(const SurfaceGraph& graph, int iterations,
                                             double sigma, const NodeMask& box_foreground) {
  if (iterations < 0 || !(sigma > 0.0) || !std::isfinite(sigma)) {
    throw Error("normal filter: " + std::to_string(iterations) + " iterations, sigma " +
                std::to_string(sigma) + ": expected iterations >= 0 and a finite sigma > 0");
  }
  const std::int32_t n = graph.numNodes();
  if (!box_foreground.empty() && box_foreground.size() != static_cast<std::size_t>(n))
    throw Error("normal filter: " + std::to_string(box_foreground.size()) +
                " box foreground flags for " + std::to_string(n) + " nodes");
  // F and its one ring: the ends of every link that touches F.
  // Only these take part, as if the graph held nothing else: a box region's graph (F and its
  // ring, box_region.h) then filters exactly as the whole mesh's does.
  std::vector<std::uint8_t> taken(n, box_foreground.empty() ? 1 : 0);
  for (std::int32_t i = 0; !box_foreground.empty() && i < n; ++i) {
    if (!box_foreground[i]) continue;
    taken[i] = 1;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      taken[graph.neighbors[k]] = 1;
  }
  std::vector<std::int32_t> active;
  for (std::int32_t i = 0; i < n; ++i)
    if (taken[i]) active.push_back(i);
  std::vector<Eigen::Vector3d> normals = graph.normals, next = graph.normals;
  const double scale = -0.5 / (sigma * sigma);
  for (int pass = 0; pass < iterations; ++pass) {
    for (std::int32_t i : active) {
      const Eigen::Vector3d& own = normals[i];
      if (own.isZero()) {
        next[i] = own;
        continue;
      }
      Eigen::Vector3d sum = graph.areas[i] * own;
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const Eigen::Vector3d& other = normals[graph.neighbors[k]];
        if (!taken[graph.neighbors[k]] || other.isZero()) continue;
        sum +=
            graph.areas[graph.neighbors[k]] * std::exp(scale * (own - other).squaredNorm()) * other;
      }
      const double length = sum.norm();
      next[i] = length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(sum / length) : own;
    }
    normals.swap(next);
  }
  return normals;
}

}  // namespace grabcut3d
