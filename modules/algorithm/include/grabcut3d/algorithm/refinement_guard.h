#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d {

/// The box as a constraint on the refinement: the user framed the object, so its projection
/// spans the box region (the tightness prior of Lempitsky et al., ICCV 2009). The span of some
/// labels is the smallest, over the boxes and the two image axes, of their projected extent
/// (boxExtent of box_edge_prior.h) over that of the box's F, the nodes inside every frustum:
/// 1 when the labels reach as far as F in every box. (With one box F fills its rectangle; with
/// several, a wide second box sees F, the frusta's intersection, as a small part of itself.)
/// Not in Meyer and Do's paper. Two rules:
/// - an iteration whose object spans less than `collapse_ratio` times the previous labels' span
///   shrank the object to a sliver of itself: it is refused, and the refinement stops with the
///   previous labels;
/// - final labels spanning less than `fallback_span` leave the box nearly uncovered: the answer
///   is wrong, and the best candidate is taken instead (the caller's choice), with a reason.
/// Without boxes (clicks only) every span is 1 and neither rule fires.
class RefinementGuard {
 public:
  /// `points`: node positions; `box_foreground`: F, one flag per node (as the labels).
  RefinementGuard(const std::vector<Eigen::Vector3d>& points, const NodeMask& box_foreground,
                  const std::vector<BoxPrompt>& boxes, const Parameters::Guard& parameters);

  /// The labels' span of the box region, in [0, 1].
  double span(const NodeMask& labels) const;
  bool collapses(double previous_span, double span) const {
    return span < parameters_.collapse_ratio * previous_span;
  }
  bool leavesBoxUncovered(double span) const { return span < parameters_.fallback_span; }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  const std::vector<BoxPrompt>& boxes_;
  std::vector<Eigen::Vector2d> region_extent_;  ///< per box, F's boxExtent
  Parameters::Guard parameters_;
};

}  // namespace grabcut3d
