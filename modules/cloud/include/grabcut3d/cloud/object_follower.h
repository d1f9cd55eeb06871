#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/cloud/organized_frame.h"

namespace grabcut3d {

/// How ObjectFollower carries an object from one frame to the next.
///   box_margin    the next box: the object's pixels' bounding rectangle enlarged by this
///                 fraction of its size on each side
///   gate_margin   a frame's point can be the object only within (1 + gate_margin) times the
///                 object's radius (its farthest point from its centroid) of its centroid, as last
///                 seen; the rest of the frame is left out of the cut (not a point)
///   min_kept      a cut is the object when at least this fraction of its points lie within
///                 `reach` of the object's last points; else the object is hidden in this frame
///   reach         in units of the object's radius
///   seed_reach    object seeds: a frame's point within this many object radii of the object's
///                 last inner points (those a few pixels inside its outline, away from the floor
///                 it stands on) is an object click of the cut, on a sparse grid of pixels;
///                 0: no seeds
///   seed_core     seeds come only from inner points within this many radii of the object's
///                 centre: its core, away from its rim where it meets the floor
///   whole_view    a view of the object whose radius is at least this share of the largest
///                 seen (and not more than its 1 / whole_view) is whole; the box after a
///                 smaller, partial view (a part hidden or out of view) covers the pixels of the
///                 last whole view too, enlarged as the rest; 0: off
///   refuse_fallback  a cut that left the box empty, answered by the solver's fallback (the
///                 box's region, SegmentationResult::fallback "empty: ..."), is not the object
struct FollowParameters {
  double box_margin = 0.15;
  double gate_margin = 1.0;
  double min_kept = 0.5;
  double reach = 0.25;
  double seed_reach = 0.0;
  double seed_core = 0.6;
  double whole_view = 0.0;
  bool refuse_fallback = false;
};

/// What one frame gave.
///   box       the box the frame was cut with (the first frame's: the user's)
///   hidden    no part of the object is in view (the cut found nothing near where it was): the
///             mask is empty and the next frame is tried with the same box and object
///   reason    why it is hidden, empty when it is not
///   cut       the frame's cut (its mask and triangles are the object's; both empty when hidden)
struct FollowStep {
  BoxPrompt box;
  bool hidden = false;
  std::string reason;
  OrganizedFrameResult cut;
};

/// Follows one object through the organized frames of a recording, the box of the first frame
/// given by the user. Each frame is cut by OrganizedFrameSegmenter; the object as last seen is
/// the evidence for the next frame:
/// - the box is its pixels' bounding rectangle, enlarged (box_margin); with whole_view > 0
///   (off by default: it pays on the learn recordings, not on the test ones, docs/evaluation.md),
///   after a partial view the last whole view's pixels too, since a cut in a box the visible
///   part fills keeps only that part;
/// - points far from it in 3D (gate_margin) are left out of the cut, so a nearer object that
///   passes in front, or the floor it stands on beyond its reach, cannot take its place; this
///   bound replaces the frustum's depth reach (Parameters::Frustum::depth_reach, which only the
///   first frame's cut, the user's box, keeps): a box made from a partly hidden view frames a
///   part of the object, and a reach measured from it would cut the rest;
/// - a cut whose points are mostly far from the object's last points (min_kept, reach), or, with
///   refuse_fallback (off by default, with whole_view), one the solver answered with its
///   fallback, is not the object: the object is
///   hidden, and is looked for again in the next frames with the box and points it had when last
///   seen;
/// - (seed_reach, off by default: seeds lock a wrong cut in, docs/evaluation.md) where the
///   frame's points lie on its last inner points, they are object seeds of the cut
///   (OrganizedFrameSegmenter's `seeds`).
/// Buffers are kept from frame to frame. Errors (grabcut3d::Error): those of
/// OrganizedFrameSegmenter; the first frame's box must hold a valid pixel; every frame must
/// have the first one's size (the error names both).
class ObjectFollower {
 public:
  ObjectFollower(const PixelRect& first_rect, const Parameters& parameters,
                 const FollowParameters& follow = {});
  ~ObjectFollower();

  /// The object in the next frame, seen by `camera` (the frame's own).
  template <typename PointT>
  const FollowStep& next(const pcl::PointCloud<PointT>& frame, const PinholeCamera& camera);
  const FollowStep& next(const OrganizedFrameSegmenter::FrameView& frame,
                         const PinholeCamera& camera);

  /// Frames processed so far.
  std::size_t frames() const { return frames_; }
  /// The object's points as last seen (camera coordinates of that frame).
  const std::vector<Eigen::Vector3f>& objectPoints() const { return object_points_; }

 private:
  void remember(const OrganizedFrameSegmenter::FrameView& frame, const PinholeCamera& camera);

  struct Evidence;
  FollowParameters follow_;
  Parameters followed_parameters_;  // the later frames': no depth reach
  OrganizedFrameSegmenter segmenter_;
  PixelRect rect_;
  PixelRect whole_rect_{0, 0, -1, -1};  // the pixels of the last whole view; empty: none yet
  std::vector<Eigen::Vector3f> object_points_;
  Eigen::Vector3f centre_ = Eigen::Vector3f::Zero();
  float radius_ = 0.0f;  // of the object as last seen
  float size_ = 0.0f;    // the largest radius seen: the object's own, when it was wholly in view
  double width_ = 0.0, height_ = 0.0;  // the widest and tallest pixel extents seen, in metres
  std::unique_ptr<Evidence> evidence_;
  std::vector<std::uint8_t> gate_;
  std::vector<std::uint8_t> seeds_;
  std::vector<Eigen::Vector3f> inner_points_;
  std::size_t frames_ = 0;
  int frame_width_ = 0, frame_height_ = 0;  // the first frame's; 0: none yet
  FollowStep step_;
};

template <typename PointT>
const FollowStep& ObjectFollower::next(const pcl::PointCloud<PointT>& frame,
                                       const PinholeCamera& camera) {
  return next(OrganizedFrameSegmenter::viewOf(frame), camera);
}

}  // namespace grabcut3d
