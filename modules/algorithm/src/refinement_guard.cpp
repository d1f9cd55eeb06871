#include "grabcut3d/algorithm/refinement_guard.h"

#include <algorithm>

#include "grabcut3d/algorithm/box_edge_prior.h"

namespace grabcut3d {

RefinementGuard::RefinementGuard(const std::vector<Eigen::Vector3d>& points,
                                 const NodeMask& box_foreground,
                                 const std::vector<BoxPrompt>& boxes,
                                 const Parameters::Guard& parameters)
    : points_(points), boxes_(boxes), parameters_(parameters) {
  for (const BoxPrompt& box : boxes_)
    region_extent_.push_back(boxExtent(points_, box_foreground, box));
}

double RefinementGuard::span(const NodeMask& labels) const {
  double span = 1.0;
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    const Eigen::Vector2d extent = boxExtent(points_, labels, boxes_[b]);
    for (int axis = 0; axis < 2; ++axis)
      if (region_extent_[b][axis] > 0.0)
        span = std::min(span, extent[axis] / region_extent_[b][axis]);
  }
  return span;
}

}  // namespace grabcut3d
