#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// The box-edge prior: the user drew the box around the target, so a surface that the box's
/// edge cuts through (it goes on, without a crease, outside the frustum) is a neighbour or the
/// support, not the target. The 2D analogue is the bounding-box prior of Lempitsky et al.
/// (ICCV 2009); LCCP's box rule (drop segments that reach the box's margin) is its segment
/// version. Not in Meyer and Do's paper; Parameters::BoxEdge::max_distance = 0 turns it off.

/// The object nodes that continue a surface the box cuts. A flood starts at the nodes outside
/// `box_foreground` (the hard background beyond the frustum) and runs through the
/// background-labelled nodes of the box (`labels` 0: the band the cut leaves along the
/// frustum's sides) over links of distance D <= `max_distance`; the object nodes (`labels` 1)
/// it reaches over such a link are the entries, and the object regions they open (connected
/// over such links) are the candidates. `weights.distance` holds D per link (edge_weights.h);
/// D above `max_distance` is a crease the flood does not cross. `labels` and
/// `box_foreground` have one entry per node; so has the result (1 = reached).
/// Each connected region of the flood counts only when its seeds number at least
/// `min_seed_ratio` times the square root of its nodes: a surface the box edge cuts meets the
/// frustum along a line, while the target's own surface can touch it through a few stray links
/// (a noisy silhouette) and would be flooded whole.
std::vector<std::uint8_t> surfaceCrossingTheBox(const SurfaceGraph& graph,
                                                const EdgeWeights& weights,
                                                const NodeMask& box_foreground,
                                                const NodeMask& labels, double max_distance,
                                                double min_seed_ratio);

/// How much of the boxes the flagged points span: the smallest, over the boxes and the two image
/// axes, of the extent of the points' projections (those in front of the camera, clamped to
/// the rectangle) divided by the rectangle's extent. 0 when no flagged point projects in front
/// of every camera; 1 when no box is given (nothing to compare with).
double boxSpan(const std::vector<Eigen::Vector3d>& points, const std::vector<std::uint8_t>& flags,
               const std::vector<BoxPrompt>& boxes);

/// The extent in pixels (u, v) of the flagged points' projections in `box`, clamped to its
/// rectangle and counting the pixel itself (one point: 1 x 1); (0, 0) when none is in front of
/// the camera. boxSpan divides it by the rectangle's extent.
Eigen::Vector2d boxExtent(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<std::uint8_t>& flags, const BoxPrompt& box);

/// `labels` without surfaceCrossingTheBox(...) when what remains still spans at least
/// `min_span` of every box (boxSpan): the target fills its box, so a removal that leaves too
/// little of it ate the target (a tight box cuts the target's own surface, or the flood leaked
/// through a crease too weak to stop it) and is refused, leaving `labels` as they are. So is a
/// removal that would take a node of `always_keep` (the faces of object clicks: the user said
/// that surface is the object).
std::vector<std::uint8_t> dropSurfaceCrossingTheBox(
    const SurfaceGraph& graph, const EdgeWeights& weights, const NodeMask& box_foreground,
    const NodeMask& labels, const std::vector<BoxPrompt>& boxes, double max_distance,
    double min_span, const std::vector<std::int32_t>& always_keep = {});

/// The prior as a stage of the refinement: built once per segmentation, applied after each cut.
/// Inactive (apply returns the labels) without boxes or with BoxEdge::max_distance 0.
class BoxEdgePrior {
 public:
  /// `inside`: the box's F with the object clicks' discs (a disc that pokes out of the frustum
  /// is the user's object, not a surface the box cuts); `always_keep`: the object-clicked nodes.
  BoxEdgePrior(const SurfaceGraph& graph, const EdgeWeights& weights, NodeMask inside,
               const std::vector<BoxPrompt>& boxes, const Parameters::BoxEdge& parameters,
               std::vector<std::int32_t> always_keep);
  bool active() const { return active_; }
  NodeMask apply(NodeMask labels) const;

 private:
  const SurfaceGraph& graph_;
  const EdgeWeights& weights_;
  NodeMask inside_;
  const std::vector<BoxPrompt>& boxes_;
  Parameters::BoxEdge parameters_;
  std::vector<std::int32_t> always_keep_;
  bool active_;
};

}  // namespace grabcut3d
