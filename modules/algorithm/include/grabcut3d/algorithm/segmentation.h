#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/colour_term.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/prompt.h"
#include "grabcut3d/algorithm/stage_timer.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// What one segmentation produced.
struct SegmentationResult {
  NodeMask labels;                      ///< per node: 1 object, 0 rest
  std::int64_t initial_foreground = 0;  ///< nodes inside the box(es)
  std::int64_t object_nodes = 0;        ///< nodes labelled 1
  int iterations = 0;                   ///< graph-cut solves run
  bool converged = false;  ///< the last solve left the labels unchanged (else the cap stopped it)
  /// The colour term took part in at least one cut (colour.weight > 0, the graph has colours,
  /// and both F and the rest had colour samples).
  bool colour_active = false;
  /// Why the labels are not the last cut's (refinement_guard.h), empty when they are:
  /// "collapse: ..." (an iteration was refused) or "empty: ..." (the box was left nearly
  /// uncovered and a candidate was taken instead).
  std::string fallback;
  int refused_iteration = 0;  ///< the iteration the collapse guard refused (0: none)
  double gamma = 0.0;         ///< the smoothness weight the cuts used (effectiveGamma)
  /// E(L) of the final labels under the last data term (the box region's own data term when
  /// that region is the fallback).
  double energy = 0.0;
  std::vector<double> energy_per_iteration;
  EdgeWeights weights;  ///< normalisers and per-link terms, for reports and tests
  StageTimings timings;
};

/// E(L) = sum_f U(l_f) + gamma * sum over undirected links with different labels of
/// exp(-D / sigma_v), for the data term of `foreground` (F; the rest is B with cost K for
/// the label 1, infinite by default; F's cost of the label 1 is data.object_cost, 0 when empty),
/// plus the colour term's cost of each label of F when it is active.
double segmentationEnergy(const SurfaceGraph& graph, const EdgeWeights& weights,
                          const DataTerm& data, const NodeMask& foreground, const NodeMask& labels,
                          const Parameters& parameters, const ColourTerm& colour = {});

/// The stateful solver: holds a graph and the parameters; each segment() call runs the
/// iterative refinement of one prompt. Its flow network is built once per call and reused
/// across the refinement's iterations: only the terminal capacities change.
class GrabCutSolver {
 public:
  GrabCutSolver(std::shared_ptr<const SurfaceGraph> graph, const Parameters& parameters);
  ~GrabCutSolver();

  /// 3D GrabCut of the prompt. The edge weights' normalisers, the filter's scales and the
  /// visibility test come from the box's F alone (clicks change none of them). Clicks: their
  /// discs join F (object) or leave it (background) and stay tied to their label
  /// (ClickConstraints); a new click is one more call on the same solver. Throws Error for an
  /// initial foreground of the wrong size, an invalid box or a click outside the graph.
  SegmentationResult segment(const Prompt& prompt) const;

  const Parameters& parameters() const { return parameters_; }
  const SurfaceGraph& graph() const { return *graph_; }

  /// Hears each stage of segment() as it starts (the names of SegmentationResult::timings).
  void setStageListener(StageListener listener) { listener_ = std::move(listener); }

  /// Lets another thread stop segment(): it checks the token as each stage starts and polls it
  /// in the data term's search and in max-flow, and throws Cancelled once it is set. The solver
  /// keeps no state between calls, so the next segment() (with a fresh token) gives the labels
  /// it would have given had the cancelled call never run.
  void setCancelToken(CancelToken token) { cancel_ = std::move(token); }

 private:
  std::shared_ptr<const SurfaceGraph> graph_;
  Parameters parameters_;
  StageListener listener_;
  CancelToken cancel_;
};

/// One-shot form: 3D GrabCut of `graph` prompted by `boxes`.
SegmentationResult segmentSurface(const SurfaceGraph& graph, const std::vector<BoxPrompt>& boxes,
                                  const Parameters& parameters = {});

}  // namespace grabcut3d
