#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d {

/// The box as a constraint on the refinement: the user framed the object, so its projection
/// spans the rectangle (the tightness prior of Lempitsky et al., ICCV 2009; boxSpan of
/// box_edge_prior.h measures it: 1 when it touches the four sides of every box). Not in Meyer
/// and Do's paper. Two rules:
/// - an iteration whose object spans less than `collapse_ratio` times the previous labels' span
///   shrank the object to a sliver of itself: it is refused, and the refinement stops with the
///   previous labels;
/// - final labels spanning less than `fallback_span` leave the box nearly uncovered: the answer
///   is wrong, and the best candidate is taken instead (the caller's choice), with a reason.
/// Without boxes (clicks only) every span is 1 and neither rule fires.
class RefinementGuard {
 public:
  /// `points`: node positions (one per node of the labels the guard is given).
  RefinementGuard(const std::vector<Eigen::Vector3d>& points, const std::vector<BoxPrompt>& boxes,
                  const Parameters::Guard& parameters);

  /// boxSpan of the flagged nodes over the boxes, in [0, 1].
  double span(const NodeMask& labels) const;
  bool collapses(double previous_span, double span) const {
    return span < parameters_.collapse_ratio * previous_span;
  }
  bool leavesBoxUncovered(double span) const { return span < parameters_.fallback_span; }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  const std::vector<BoxPrompt>& boxes_;
  Parameters::Guard parameters_;
};

}  // namespace grabcut3d
