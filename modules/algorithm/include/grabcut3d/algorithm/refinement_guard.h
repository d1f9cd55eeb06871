#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d {

/// The box as a constraint on the refinement: the user framed the object, so its projection
/// spans the box region (the tightness prior of Lempitsky et al., ICCV 2009). The span of some
/// labels in a box is the smaller, over the two image axes, of their projected extent
/// (boxExtent of box_edge_prior.h) over that of the box's F, the nodes inside every frustum
/// (with one box F fills its rectangle; with several, a wide second box sees F, the frusta's
/// intersection, as a small part of itself). Their span is the largest over the boxes: a box
/// drawn loosely in one view says little, and a collapsed or empty object spans none.
/// Not in Meyer and Do's paper. Two rules:
/// - an iteration whose object spans less than `collapse_ratio` times the previous labels' span
///   shrank the object to a sliver of itself: it is refused, and the refinement stops with the
///   previous labels (accept);
/// - final labels spanning less than `fallback_span` leave the box nearly uncovered: the answer
///   is wrong, and the widest iteration's labels are taken instead, else the box's region
///   (settle).
/// Without boxes (clicks only) every span is 1 and neither rule fires. With both rules off no
/// span is measured.
class RefinementGuard {
 public:
  /// `points`: node positions; `box_foreground`: F, one flag per node (as the labels). With
  /// Parameters::Guard::visible_span, a box's spans count only the nodes of F its camera sees:
  /// `seen_in_each_box`, visibleInEachBox of F, one mask per box (empty: all of F counts). All
  /// three are referenced, not copied: they outlive the guard.
  RefinementGuard(const std::vector<Eigen::Vector3d>& points, const NodeMask& box_foreground,
                  const std::vector<BoxPrompt>& boxes, const Parameters::Guard& parameters,
                  const std::vector<NodeMask>& seen_in_each_box = kAllSeen);

  /// The labels' span of the box region, in [0, 1].
  double span(const NodeMask& labels) const;
  bool collapses(double previous_span, double span) const {
    return span < parameters_.collapse_ratio * previous_span;
  }
  bool leavesBoxUncovered(double span) const { return span < parameters_.fallback_span; }

  /// Iteration `iteration`'s labels (1 for the first): true when the refinement takes them;
  /// false when they collapse the object against the labels last taken (the first iteration
  /// is always taken), and then reason() says so.
  bool accept(const NodeMask& labels, int iteration);

  /// The labels taken last leave the box uncovered (the fallback will replace them).
  bool boxLeftUncovered() const { return enabled() && leavesBoxUncovered(taken_span_); }

  /// The refinement's answer, given the labels it took last: those labels when they span
  /// enough of the box; else the widest labels taken, else `box_region()` (called only then).
  /// reason() says when the answer is not `labels`.
  NodeMask settle(NodeMask labels, const std::function<NodeMask()>& box_region);

  /// Why the labels are not the last cut's: "collapse: ..." or "empty: ..."; empty otherwise.
  const std::string& reason() const { return reason_; }

 private:
  bool enabled() const {
    return parameters_.collapse_ratio > 0.0 || parameters_.fallback_span > 0.0;
  }

  const std::vector<Eigen::Vector3d>& points_;
  const std::vector<BoxPrompt>& boxes_;
  std::vector<Eigen::Vector2d> region_extent_;  ///< per box, F's boxExtent
  static const std::vector<NodeMask> kAllSeen;
  const std::vector<NodeMask>& seen_;  ///< per box with visible_span: the nodes of F it sees
  Parameters::Guard parameters_;
  double taken_span_ = 1.0;  ///< the span of the labels taken last
  NodeMask widest_;          ///< the labels taken that span the box best
  double widest_span_ = -1.0;
  std::string reason_;
};

}  // namespace grabcut3d
