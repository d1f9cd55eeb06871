#include "grabcut3d/algorithm/refinement_guard.h"

#include <algorithm>
#include <sstream>

#include "grabcut3d/algorithm/box_edge_prior.h"
#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

// A span in a reason: three decimals.
std::string spanText(double span) {
  std::ostringstream text;
  text.precision(3);
  text << std::fixed << span;
  return text.str();
}

}  // namespace

const std::vector<NodeMask> RefinementGuard::kAllSeen;

RefinementGuard::RefinementGuard(const std::vector<Eigen::Vector3d>& points,
                                 const NodeMask& box_foreground,
                                 const std::vector<BoxPrompt>& boxes,
                                 const Parameters::Guard& parameters,
                                 const std::vector<NodeMask>& seen_in_each_box)
    : points_(points),
      boxes_(boxes),
      seen_(parameters.visible_span ? seen_in_each_box : kAllSeen),
      parameters_(parameters) {
  if (!seen_.empty() && seen_.size() != boxes_.size())
    throw Error("refinement guard: " + std::to_string(seen_.size()) + " visibility masks for " +
                std::to_string(boxes_.size()) + " boxes");
  if (!enabled()) return;
  for (std::size_t b = 0; b < boxes_.size(); ++b)
    region_extent_.push_back(
        boxExtent(points_, seen_.empty() ? box_foreground : seen_[b], boxes_[b]));
}

double RefinementGuard::span(const NodeMask& labels) const {
  if (region_extent_.empty()) return 1.0;
  double widest = 0.0;
  NodeMask seen_labels;
  for (std::size_t b = 0; b < region_extent_.size(); ++b) {
    if (!seen_.empty()) {
      seen_labels.resize(labels.size());
      for (std::size_t i = 0; i < labels.size(); ++i) seen_labels[i] = labels[i] && seen_[b][i];
    }
    const Eigen::Vector2d extent =
        boxExtent(points_, seen_.empty() ? labels : seen_labels, boxes_[b]);
    double span = 1.0;
    for (int axis = 0; axis < 2; ++axis)
      if (region_extent_[b][axis] > 0.0)
        span = std::min(span, extent[axis] / region_extent_[b][axis]);
    widest = std::max(widest, span);
  }
  return widest;
}

bool RefinementGuard::accept(const NodeMask& labels, int iteration) {
  if (!enabled()) return true;
  const double labels_span = span(labels);
  if (iteration > 1 && collapses(taken_span_, labels_span)) {
    reason_ = "collapse: iteration " + std::to_string(iteration) +
              " shrank the object's span of the box from " + spanText(taken_span_) + " to " +
              spanText(labels_span) + "; the labels before it are kept";
    return false;
  }
  taken_span_ = labels_span;
  if (parameters_.fallback_span > 0.0 && labels_span > widest_span_)
    widest_ = labels, widest_span_ = labels_span;
  return true;
}

NodeMask RefinementGuard::settle(NodeMask labels, const std::function<NodeMask()>& box_region) {
  if (!enabled() || !leavesBoxUncovered(taken_span_)) return labels;
  const std::string what = "empty: the object spans " + spanText(taken_span_) +
                           " of the box (expected at least " + spanText(parameters_.fallback_span) +
                           "); ";
  if (!leavesBoxUncovered(widest_span_)) {
    reason_ = what + "the widest iteration's labels are taken";
    return std::move(widest_);
  }
  reason_ = what + "the box's region is taken";
  return box_region();
}

}  // namespace grabcut3d
