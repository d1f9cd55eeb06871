#include "grabcut3d/algorithm/refinement_guard.h"

#include "grabcut3d/algorithm/box_edge_prior.h"

namespace grabcut3d {

RefinementGuard::RefinementGuard(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<BoxPrompt>& boxes,
                                 const Parameters::Guard& parameters)
    : points_(points), boxes_(boxes), parameters_(parameters) {}

double RefinementGuard::span(const NodeMask& labels) const {
  return boxSpan(points_, labels, boxes_);
}

}  // namespace grabcut3d
