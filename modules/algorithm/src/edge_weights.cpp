#include "grabcut3d/algorithm/edge_weights.h"

#include <algorithm>
#include <cmath>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/normal_filter.h"

namespace grabcut3d {

bool isConvexLink(const Eigen::Vector3d& normal_i, const Eigen::Vector3d& position_i,
                  const Eigen::Vector3d& normal_j, const Eigen::Vector3d& position_j) {
  return (normal_i - normal_j).dot(position_i - position_j) > 0.0;
}

double angularDistance(const Eigen::Vector3d& normal_i, const Eigen::Vector3d& position_i,
                       const Eigen::Vector3d& normal_j, const Eigen::Vector3d& position_j,
                       const Parameters& parameters) {
  if (normal_i.isZero() || normal_j.isZero()) return 0.0;
  const double cosine = std::clamp(normal_i.dot(normal_j), -1.0, 1.0);
  const double mu = isConvexLink(normal_i, position_i, normal_j, position_j)
                        ? parameters.energy.mu_convex
                        : parameters.energy.mu_concave;
  return mu * (1.0 - cosine);
}

namespace {

// A depth camera's surface: terraces and steps. A Kinect frame's depth is quantised, so a
// quarter or more of its links join faces of identical normals (|n_i - n_j| < 0.01, the flat
// terraces) and another quarter or more bend by over `sigma` (the steps between them; an OSD
// frame: about half and 40%). A clean mesh has the terraces but few steps (its creases are a
// small share of its links); a coarse model (the PSB's) or a mesh with noise on every vertex
// has steps but no terraces: filtering rounds their creases off, and they are left alone.
bool isTerraced(const SurfaceGraph& graph, const NodeMask& box_foreground, double sigma) {
  std::int64_t links = 0, steps = 0, flat = 0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    if (!box_foreground.empty() && !box_foreground[i]) continue;
    const Eigen::Vector3d& own = graph.normals[i];
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const Eigen::Vector3d& other = graph.normals[graph.neighbors[k]];
      if (own.isZero() || other.isZero()) continue;  // a degenerate face bends nothing
      const double bend = (own - other).squaredNorm();
      ++links;
      steps += bend > sigma * sigma;
      flat += bend < 1e-4;
    }
  }
  return 4 * steps > links && 4 * flat > links;
}

}  // namespace

EdgeWeights computeEdgeWeights(const SurfaceGraph& graph, const Parameters& parameters,
                               const NodeMask& box_foreground) {
  const std::int32_t n = graph.numNodes();
  if (!box_foreground.empty() && box_foreground.size() != static_cast<std::size_t>(n)) {
    throw Error("edge weights: the box foreground has " + std::to_string(box_foreground.size()) +
                " entries for " + std::to_string(n) + " nodes");
  }
  EdgeWeights weights;
  // d_theta goes into `distance` and is turned into D in place: no array of its own to touch.
  weights.distance.resize(graph.neighbors.size());
  std::vector<double>& angular = weights.distance;
  double geodesic_sum = 0.0, angular_sum = 0.0;
  // Filtered normals where asked for: a depth camera's noise would otherwise make every link
  // look like a small crease and hide the shallow real ones (normal_filter.h).
  // The filter reaches about sqrt(passes) links; held to an eighth of F's extent
  // (about sqrt(|F|) links), so that a coarse input, whose objects span a few links, is
  // not flattened: passes <= |F| / 64.
  const std::int64_t foreground_nodes =
      box_foreground.empty() ? n
                             : std::count_if(box_foreground.begin(), box_foreground.end(),
                                             [](std::uint8_t r) { return r != 0; });
  const int passes = static_cast<int>(
      std::min<std::int64_t>(parameters.normal_filter.iterations, foreground_nodes / 64));
  std::vector<Eigen::Vector3d> filtered;
  if (passes > 0 && isTerraced(graph, box_foreground, parameters.normal_filter.sigma))
    filtered = filteredNormals(graph, passes, parameters.normal_filter.sigma, box_foreground);
  weights.normals_filtered = !filtered.empty();
  const std::vector<Eigen::Vector3d>& normals = filtered.empty() ? graph.normals : filtered;
  for (std::int32_t i = 0; i < n; ++i) {
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      angular[k] = angularDistance(normals[i], graph.positions[i], normals[j], graph.positions[j],
                                   parameters);
      // Each undirected link once: from its smaller end.
      if (i < j && (box_foreground.empty() || box_foreground[i] || box_foreground[j])) {
        geodesic_sum += graph.geodesic[k];
        angular_sum += angular[k];
        ++weights.normalising_links;
      }
    }
  }
  if (weights.normalising_links > 0) {
    weights.mean_geodesic = geodesic_sum / double(weights.normalising_links);
    weights.mean_angular = angular_sum / double(weights.normalising_links);
  }
  const double geodesic_scale =
      weights.mean_geodesic > 0.0 ? parameters.energy.alpha / weights.mean_geodesic : 0.0;
  const double angular_scale =
      weights.mean_angular > 0.0 ? (1.0 - parameters.energy.alpha) / weights.mean_angular : 0.0;
  weights.smoothness.resize(graph.neighbors.size());
  for (std::size_t k = 0; k < graph.neighbors.size(); ++k) {
    weights.distance[k] = geodesic_scale * graph.geodesic[k] + angular_scale * angular[k];
    weights.smoothness[k] = std::exp(-weights.distance[k] / parameters.energy.sigma_v);
  }
  return weights;
}

}  // namespace grabcut3d
