#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// Convexity of the link between nodes i and j from their normals and positions (the local
/// convexity criterion of LCCP): convex when (n_i - n_j) . (c_i - c_j) > 0, i.e. the normals
/// open away from each other. Symmetric in i and j; it needs consistently oriented normals.
bool isConvexLink(const Eigen::Vector3d& normal_i, const Eigen::Vector3d& position_i,
                  const Eigen::Vector3d& normal_j, const Eigen::Vector3d& position_j);

/// d_theta = mu * (1 - cos theta), theta the angle between the normals, mu = mu_convex or
/// mu_concave. A zero normal (degenerate face) counts as coplanar: it carries no evidence of a
/// crease, so it must not create one.
double angularDistance(const Eigen::Vector3d& normal_i, const Eigen::Vector3d& position_i,
                       const Eigen::Vector3d& normal_j, const Eigen::Vector3d& position_j,
                       const Parameters& parameters);

/// Per-link terms of the energy, indexed like SurfaceGraph::neighbors (m entries, symmetric).
struct EdgeWeights {
  std::vector<double> distance;    ///< D = alpha d_delta/<d_delta> + (1-alpha) d_theta/<d_theta>
  std::vector<double> smoothness;  ///< exp(-D / sigma_v), before the factor gamma
  double mean_geodesic = 0.0;      ///< <d_delta>
  double mean_angular = 0.0;       ///< <d_theta>
  std::int64_t normalising_links = 0;  ///< undirected links the means were taken over
  /// d_theta came from filtered normals (Parameters::NormalFilter::iterations: the region was
  /// terraced); the data term then uses sigma_u * Parameters::Energy::filtered_sigma_u_factor.
  bool normals_filtered = false;
};

/// Computes D and the smoothness weight of every link. The normalisers <d_delta> and
/// <d_theta> are means over the undirected links with at least one end in `box_foreground` (the
/// initial foreground): they describe the surface the user pointed at, and they do not depend
/// on how much scene lies outside the boxes. A mean of zero (e.g. a flat region: no angle)
/// makes that term zero rather than undefined. `box_foreground` has one entry per node; an empty
/// one falls back to every link.
EdgeWeights computeEdgeWeights(const SurfaceGraph& graph, const Parameters& parameters,
                               const NodeMask& box_foreground);

}  // namespace grabcut3d
