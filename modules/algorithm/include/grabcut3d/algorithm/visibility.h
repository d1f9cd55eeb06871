#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"

namespace grabcut3d {

/// Which of the `candidates` (one flag per point) the user could see in the box they drew:
/// a candidate is visible in a box when no other candidate lies in front of it, within the
/// box's rectangle, from the box's camera, and visible overall when it is visible in at least
/// one box. `points` are the node positions (face centroids); the result has one entry per
/// point (0 for non-candidates).
///
/// How: a depth buffer over the rectangle, the candidates splatted at their projected
/// positions. Its cells are sized so that about `points_per_cell` candidates fall in each (a
/// cell much smaller than the spacing of the projected points would let hidden points show
/// through the gaps), and a candidate is visible when its depth is within `thickness` (scene
/// units: how far behind the nearest surface still counts as that surface) of its cell's
/// nearest depth.
std::vector<std::uint8_t> visibleInBoxes(const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<std::uint8_t>& candidates,
                                         const std::vector<BoxPrompt>& boxes, double thickness,
                                         double points_per_cell = 4.0);

/// visibleInBoxes box by box: one flag per point for each box (its union is visibleInBoxes).
std::vector<std::vector<std::uint8_t>> visibleInEachBox(const std::vector<Eigen::Vector3d>& points,
                                                        const std::vector<std::uint8_t>& candidates,
                                                        const std::vector<BoxPrompt>& boxes,
                                                        double thickness,
                                                        double points_per_cell = 4.0);

/// The size a box frames at `depth` (camera z, scene units): its rectangle's larger side.
double boxSizeAtDepth(const BoxPrompt& box, double depth);

/// The frustum limited in depth by what the box's camera sees (Parameters::Frustum::depth_reach):
/// the `candidates` that, in every box, lie no farther than the median depth of the surface
/// seen (the nearest candidate of each cell, cells as in visibleInBoxes) plus `reach` times the
/// box's size there (boxSizeAtDepth). The user framed what they saw, and an object is about as
/// deep as it is wide, so what lies far behind it (the far side of a model, a wall) is not the
/// object: the viewer's `d` key, made automatic. Candidates outside a box's rectangle are not
/// limited by it. Throws grabcut3d::Error unless reach > 0.
std::vector<std::uint8_t> withinDepthReach(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<std::uint8_t>& candidates,
                                           const std::vector<BoxPrompt>& boxes, double reach,
                                           double points_per_cell = 4.0);

/// The frustum limited in depth where the box's camera cannot see (Parameters::Frustum::
/// hidden_reach): as withinDepthReach, but a candidate beyond the reach leaves only when it is
/// also hidden: more than `thickness` (scene units) behind the nearest candidate of its cell and
/// of each non-empty cell around it (3 x 3). The far side of a model framed from one side goes;
/// a wall or floor the camera sees around the object stays, and so does the far side of an edge
/// in a depth frame, which shares silhouette cells with the near side. Throws grabcut3d::Error
/// unless reach > 0 and thickness >= 0.
std::vector<std::uint8_t> withinHiddenReach(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<std::uint8_t>& candidates,
                                            const std::vector<BoxPrompt>& boxes, double reach,
                                            double thickness, double points_per_cell = 4.0);

/// The component filter's per-node weight factors (a stage of GrabCutSolver::segment): 1 where
/// a box camera sees the node of `foreground` (visibleInBoxes, thickness `thickness`),
/// `hidden_weight` where it is hidden behind nearer surface of the box: the user drew the box
/// around what they saw, not around a neighbour hidden behind it. Empty (all alike) without
/// boxes or with hidden_weight 1.
std::vector<double> visibilityFactors(const std::vector<Eigen::Vector3d>& points,
                                      const std::vector<std::uint8_t>& foreground,
                                      const std::vector<BoxPrompt>& boxes, double thickness,
                                      double hidden_weight);
/// The same from visibleInEachBox's flags of `foreground` (one mask per box; none: empty).
std::vector<double> visibilityFactors(
    const std::vector<std::vector<std::uint8_t>>& seen_in_each_box, double hidden_weight);

}  // namespace grabcut3d
