#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/node_mask.h"

namespace grabcut3d {

/// Which parts of the object are one object partly hidden behind a nearer surface, as the box
/// cameras see them. A can in front of a box splits the box's visible surface in two: the mesh
/// (and the face graph) has no link across the can, so the cut's object falls apart, and the
/// component filter would keep one piece. Seen from the box camera, the gap between the pieces
/// is covered by the can: surface nearer to the camera than both pieces, met at a depth jump.
///
/// How: per box, a grid over the rectangle (cells sized like visibleInBoxes', about
/// `points_per_cell` nodes of `box_foreground` each) holds each cell's front node: the nearest
/// node of F that projects into it. Two object parts are joined in a box when a path of grid
/// cells (4-neighbours) leads from a cell of one to a cell of the other through cells that are
/// empty or whose front node is background and nearer than the start by more than `margin`
/// (scene units), with at least one such nearer cell on the path (the occluder, also nearer than
/// the arrival by `margin`), and the two ends' depths differ by at most `continuity` (the hidden
/// surface goes on at about the depth where it disappears). Surface in front of an object that
/// meets it without a depth jump (the table before a cup's foot) is never crossed. The occluder
/// must hide what is missing: at least one of its cells holds nothing behind its front node by
/// more than `margin`. A scan seen from one side lacks the surface behind its occluders; a
/// closed mesh has it (the occluder's back, the object's hidden part), and there the pieces are
/// apart because the cut parted them, not because the mesh is missing between them.
/// Not in Meyer and Do's paper; Parameters::ComponentFilter::occlusion_margin_links = 0 turns it
/// off.
class OcclusionJoin {
 public:
  OcclusionJoin() = default;  ///< inactive: joins nothing
  /// `points`: node positions; `box_foreground`: the frustum's nodes, one flag per node: F
  /// before any depth reach (withinDepthReach), since surface the reach leaves out is still
  /// behind the occluder and must not look missing.
  OcclusionJoin(const std::vector<Eigen::Vector3d>& points, const NodeMask& box_foreground,
                const std::vector<BoxPrompt>& boxes, double margin, double continuity,
                double points_per_cell = 4.0);

  bool active() const { return !grids_.empty(); }

  /// Union of the parts joined across an occluder in any box: for each part id of `part` (one
  /// entry per node, -1 off the object, ids 0 .. parts - 1) the smallest part id of its group.
  /// Only the `max_sources` parts of largest `part_weight` (one entry per part) start paths, and
  /// only parts of at least `min_weight_ratio` times the largest take part: a fleck behind an
  /// occluder is noise, not the hidden half of the object.
  std::vector<std::int32_t> groups(const std::vector<std::int32_t>& part, std::int32_t parts,
                                   const std::vector<double>& part_weight,
                                   double min_weight_ratio = 0.01,
                                   std::int32_t max_sources = 16) const;

 private:
  struct Grid {
    std::int32_t columns = 0, rows = 0;
    std::vector<std::int32_t> front;  ///< per cell, the nearest node of F, -1: empty
    std::vector<double> depth;        ///< per cell, its depth in the box camera
    std::vector<std::uint8_t> hides;  ///< per cell, nothing of F behind the front by > margin
  };
  Grid grid(const std::vector<Eigen::Vector3d>& points, const NodeMask& box_foreground,
            const BoxPrompt& box, double points_per_cell) const;

  std::vector<Grid> grids_;
  double margin_ = 0.0, continuity_ = 0.0;
};

}  // namespace grabcut3d
