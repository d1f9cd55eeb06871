#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/colour_term.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/occlusion_join.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// The labels with only one connected part of the object (links of the graph) kept: the part
/// of largest total `weight` (one entry per node; empty: the face areas). Ties go to the part
/// holding the smallest node index. `labels` has one entry per node (1 = object).
///
/// `hole_bridge` > 0 (a length, in the units of the positions) also keeps parts that lie across
/// a hole of the surface: where the graph falls apart into separate pieces (no path of links at
/// all, e.g. where a depth camera's mesher drops the faces seen edge-on at a bowl's rim or a
/// box's top edge), a piece's heaviest part is kept when one of its border nodes (fewer than
/// three links: a face with an open edge) lies within `hole_bridge` of a border node of a kept
/// part, repeatedly, so the object is not cut at the scanner's holes. Parts separated from the
/// kept one by nodes labelled background (a patch of table cut loose) are still dropped: that
/// separation is evidence, a hole is not; and where a box cuts a surface the faces at the cut
/// keep their links (to the ring of the box region), so they are no border.
///
/// `occlusion` (occlusion_join.h): parts it joins across an occluder in a box camera's view are
/// one part here: weighed together when the heaviest is chosen, kept together, bridged together.
///
/// `always_keep` (node indices, e.g. the faces of object clicks): the parts holding any of them
/// are kept too, besides the heaviest (and bridge to other pieces like it), so the filter never
/// drops a node the user marked as object.
///
/// Why: the energy calls object anything the cut can enclose along concave creases, so besides
/// the target it can pick up pockets of other things that lie in the box, such as the inside
/// of a neighbouring cup or the strip of a neighbour's chamfered crease. The user drew the box
/// around one object. The segmentation weighs the parts by the data term's cost of calling
/// them background, sum over the part of 1 - exp(-G / sigma_u): the part that is deepest
/// inside the box's evidence, not merely the biggest (on Kinect scenes a patch of table cut
/// loose by noise can outgrow the object). This is not in Meyer and Do's paper;
/// Parameters::ComponentFilter::enabled turns it off.
std::vector<std::uint8_t> keepLargestComponent(const SurfaceGraph& graph, const NodeMask& labels,
                                               const std::vector<double>& weight = {},
                                               double hole_bridge = 0.0,
                                               const std::vector<std::int32_t>& always_keep = {},
                                               const OcclusionJoin& occlusion = OcclusionJoin());

/// The filter as a stage of the refinement: built once per segmentation, applied after each cut
/// (after the box-edge prior). Parts are weighed by the data term's cost of calling them
/// background (and the colour term's case for the object, when active), times the visibility
/// factors. Inactive (apply returns the labels) when ComponentFilter::enabled is false.
class ComponentFilter {
 public:
  /// `link_length`: medianLinkLength of F, the unit of hole_bridge_links; `visibility`: per-node
  /// factors of the part weights (empty: all 1); `always_keep`: the object-clicked nodes;
  /// `occlusion`: the joins across occluders (inactive: none).
  ComponentFilter(const SurfaceGraph& graph, const Parameters::ComponentFilter& parameters,
                  double link_length, std::vector<double> visibility,
                  std::vector<std::int32_t> always_keep, OcclusionJoin occlusion = {});
  bool active() const { return enabled_; }
  NodeMask apply(const NodeMask& labels, const DataTerm& data, const ColourTerm& colour) const;

 private:
  const SurfaceGraph& graph_;
  bool enabled_;
  double hole_bridge_;
  std::vector<double> visibility_;
  std::vector<std::int32_t> always_keep_;
  OcclusionJoin occlusion_;
};

}  // namespace grabcut3d
