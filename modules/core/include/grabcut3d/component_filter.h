#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/surface_graph.h"

namespace grabcut3d {

/// The labels with only one connected part of the object (links of the graph) kept: the part
/// of largest total `weight` (one entry per node; empty: the face areas). Ties go to the part
/// holding the smallest node index. `labels` has one entry per node (1 = object).
///
/// Why: the energy calls object anything the cut can enclose along concave creases, so besides
/// the target it can pick up pockets of other things that lie in the box, such as the inside
/// of a neighbouring cup or the strip of a neighbour's chamfered crease. The user drew the box
/// around one object. The segmentation weighs the parts by the data term's cost of calling
/// them background, sum over the part of 1 - exp(-G / sigma_u): the part that is deepest
/// inside the box's evidence, not merely the biggest (on Kinect scenes a patch of table cut
/// loose by noise can outgrow the object). This is not in Meyer and Do's paper;
/// Parameters::keep_largest_component turns it off.
std::vector<std::uint8_t> keepLargestComponent(const SurfaceGraph& graph,
                                               const std::vector<std::uint8_t>& labels,
                                               const std::vector<double>& weight = {});

}  // namespace grabcut3d
