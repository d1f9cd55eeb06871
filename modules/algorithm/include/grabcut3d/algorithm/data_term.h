#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// The data term of the current foreground F (Meyer and Do, eqs. 6-8), one entry per node.
struct DataTerm {
  /// g(f): shortest path length (link lengths D) from f through F to the nearest node of B;
  /// 0 on B, +infinity for faces of F that no path joins to B (a part of F with no B around).
  std::vector<double> path_distance;
  /// U(l = 0) = 1 - exp(-G / sigma_u) with G = g / <g>, for nodes of F (sigma_u times
  /// Parameters::Energy::filtered_sigma_u_factor where EdgeWeights::normals_filtered); 0 on B
  /// (their cost of the label 1 is the constant K, kept by the solver).
  std::vector<double> background_cost;
  double mean_path_distance = 0.0;  ///< <g>, over the nodes of F with a finite g
  /// The shortest-path forest: per node, the neighbour in F that its shortest path to B goes
  /// through next; -1 where the path steps straight into B, outside F, and where unreachable.
  std::vector<std::int32_t> toward_background;
  /// The nodes of F with a finite g in the order Dijkstra settled them (increasing g).
  std::vector<std::int32_t> settle_order;
  /// U(l = 1) of nodes of F: empty (0 everywhere, the paper's term) unless background clicks
  /// add their evidence (GrabCutSolver::segment with clicks, Parameters::Clicks::background_reach).
  std::vector<double> object_cost;
};

/// Multi-source Dijkstra from B into F: every node of F that touches B starts at the length of
/// its shortest link into B; paths then run only through F. Ties break by node index, so the
/// result is deterministic. `foreground` has one entry per node (1 = F). The search polls
/// `cancel` and throws Cancelled once it is set.
DataTerm computeDataTerm(const SurfaceGraph& graph, const EdgeWeights& weights,
                         const NodeMask& foreground, const Parameters& parameters,
                         const CancelToken& cancel = CancelToken());

}  // namespace grabcut3d
