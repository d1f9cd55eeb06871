#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/surface_graph.h"

namespace grabcut3d {

/// The labels with only the connected part of the object (links of the graph) of largest total
/// area kept; ties go to the part holding the smallest node index. `labels` has one entry per
/// node (1 = object).
///
/// Why: the energy calls object anything the cut can enclose along concave creases, so besides
/// the target it can pick up pockets of other things that lie in the box, such as the inside
/// of a neighbouring cup or the strip of a neighbour's chamfered crease. The user drew the box
/// around one object: the largest enclosed part is that object. This is not in Meyer and Do's
/// paper; Parameters::keep_largest_component turns it off.
std::vector<std::uint8_t> keepLargestComponent(const SurfaceGraph& graph,
                                               const std::vector<std::uint8_t>& labels);

}  // namespace grabcut3d
