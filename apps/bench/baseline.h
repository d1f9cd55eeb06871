// The paper-faithful baseline of issue 5, built only from VTK and Boost.
#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/stage_timer.h"

class vtkPolyData;

namespace grabcut3d::bench {

struct BaselineResult {
  /// ingestion, frustum, adjacency, weights, data_term, graph_build, max_flow,
  /// component_filter, output (the loop's stages summed over iterations)
  StageTimings timings;
  int iterations = 0;
  bool converged = false;
  std::int64_t initial_foreground = 0;
  double first_flow = 0.0;           ///< max-flow value of the first iteration
  std::vector<std::int32_t> object;  ///< the object's faces, increasing
};

/// Meyer and Do's method on the whole mesh, done the straightforward way:
///  - ingestion: vtkPolyData::BuildCells, then every face's centroid, Newell normal and area
///    (the formulas of grabcut3d::buildFaceGraph, so that the energies agree);
///  - frustum: BoxPrompt::contains per centroid (the prompt's definition);
///  - adjacency: vtkPolyData::BuildLinks + GetCellEdgeNeighbors for every edge of every face,
///    and the link's d_delta (centroid -> edge midpoint -> centroid);
///  - weights: D and exp(-D / sigma_v) on every link of the mesh (grabcut3d::angularDistance;
///    normalisers over the links with one end in F, as computeEdgeWeights takes them);
///  - per refinement iteration: data_term = a boost::adjacency_list over F plus a virtual
///    super-source joined to the faces of F that touch B (weight: their shortest link into B),
///    boost::dijkstra_shortest_paths, U = 1 - exp(-g / <g> / sigma_u); graph_build = a new Boost
///    flow graph over F (links into B become sink capacity); max_flow =
///    boost::boykov_kolmogorov_max_flow and its colours read back; component_filter = the
///    connected part of the object with the largest sum of U(0) over its faces (what
///    GrabCutSolver passes to grabcut3d::keepLargestComponent), when
///    Parameters::ComponentFilter::enabled is set; F := the labels; stop when they are unchanged
///    or after max_iterations solves;
///  - output: the object's face indices.
/// Needs hard background (infinite hard_background_cost), as the default parameters have.
BaselineResult runBaseline(vtkPolyData* mesh, const std::vector<BoxPrompt>& boxes,
                           const Parameters& parameters);

}  // namespace grabcut3d::bench
