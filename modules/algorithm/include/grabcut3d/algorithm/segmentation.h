#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/colour_term.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// Seconds spent per stage, in the order the stages ran.
using StageTimings = std::vector<std::pair<std::string, double>>;

/// What one segmentation produced.
struct SegmentationResult {
  std::vector<std::uint8_t> labels;     ///< per node: 1 object, 0 rest
  std::int64_t initial_foreground = 0;  ///< nodes inside the box(es)
  std::int64_t object_nodes = 0;        ///< nodes labelled 1
  int iterations = 0;                   ///< graph-cut solves run
  bool converged = false;  ///< the last solve left the labels unchanged (else the cap stopped it)
  /// The colour term took part in at least one cut (colour_weight > 0, the graph has colours,
  /// and both F and the rest had colour samples).
  bool colour_active = false;
  double energy = 0.0;  ///< E(L) of the final labels under the last data term
  std::vector<double> energy_per_iteration;
  EdgeWeights weights;  ///< normalisers and per-link terms, for reports and tests
  StageTimings timings;
};

/// E(L) = sum_f U(l_f) + gamma * sum over undirected links with different labels of
/// exp(-D / sigma_v), for the data term of `foreground` (F; the rest is B with cost K for
/// the label 1, infinite by default; F's cost of the label 1 is data.object_cost, 0 when empty),
/// plus the colour term's cost of each label of F when it is active.
double segmentationEnergy(const SurfaceGraph& graph, const EdgeWeights& weights,
                          const DataTerm& data, const std::vector<std::uint8_t>& foreground,
                          const std::vector<std::uint8_t>& labels, const Parameters& parameters,
                          const ColourTerm& colour = {});

/// The stateful solver: holds a graph and the parameters; each segment() call runs the
/// iterative refinement from an initial foreground. Its flow graph is built once per call and
/// reused across refinement iterations: only the terminal capacities change.
class GrabCutSolver {
 public:
  GrabCutSolver(std::shared_ptr<const SurfaceGraph> graph, const Parameters& parameters);
  ~GrabCutSolver();

  /// Refines the initial foreground F (one entry per node, 1 = inside the boxes).
  SegmentationResult segment(const std::vector<std::uint8_t>& initial_foreground) const;
  /// The same, with the boxes that made F, for the terms that look through their cameras
  /// (Parameters::hidden_part_weight).
  SegmentationResult segment(const std::vector<std::uint8_t>& initial_foreground,
                             const std::vector<BoxPrompt>& boxes) const;
  /// F from the boxes' frusta (node positions), then segment(F).
  SegmentationResult segment(const std::vector<BoxPrompt>& boxes) const;
  /// With corrective clicks resolved to nodes (click_prompt.h): each click's geodesic disc of
  /// Parameters::click_radius_links median link lengths (of F's links) takes the click's label,
  /// the clicked node itself always (clickConstraints). The discs of object clicks join F, those
  /// of background clicks leave it; in every refinement iteration the constrained nodes are tied
  /// to their terminal by an infinite capacity, and the component filter keeps the parts
  /// holding the object-clicked nodes besides the heaviest (a disc's other nodes keep their
  /// label, but their parts are not kept for them). The normalisers, the filter's scales and the
  /// visibility test still come from the boxes' F alone. Background clicks also add evidence:
  /// F's faces near them cost something to call object (Parameters::click_background_reach). The
  /// graph is the solver's: a new click is one more call on the same solver.
  SegmentationResult segment(const std::vector<std::uint8_t>& initial_foreground,
                             const std::vector<BoxPrompt>& boxes,
                             const std::vector<ClickSeed>& clicks) const;
  SegmentationResult segment(const std::vector<BoxPrompt>& boxes,
                             const std::vector<ClickSeed>& clicks) const;

  const Parameters& parameters() const { return parameters_; }
  const SurfaceGraph& graph() const { return *graph_; }

 private:
  std::shared_ptr<const SurfaceGraph> graph_;
  Parameters parameters_;
};

/// One-shot form: 3D GrabCut of `graph` prompted by `boxes`.
SegmentationResult segmentSurface(const SurfaceGraph& graph, const std::vector<BoxPrompt>& boxes,
                                  const Parameters& parameters = {});

}  // namespace grabcut3d
