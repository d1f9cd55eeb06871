#include "grabcut3d/cloud/object_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/frame_camera.h"

namespace grabcut3d {

namespace {

/// The voxels of `cell` metres that hold a point: "near" is within the voxel or one of its 26
/// neighbours, i.e. within cell (surely) to 2 sqrt(3) cell (at most).
class VoxelSet {
 public:
  void assign(const std::vector<Eigen::Vector3f>& points, float cell) {
    cell_ = cell;
    keys_.clear();
    for (const Eigen::Vector3f& p : points) keys_.insert(key(voxel(p)));
  }
  bool near(const Eigen::Vector3f& p) const {
    const Eigen::Vector3i v = voxel(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (keys_.count(key(v + Eigen::Vector3i(dx, dy, dz)))) return true;
    return false;
  }

 private:
  Eigen::Vector3i voxel(const Eigen::Vector3f& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  static std::int64_t key(const Eigen::Vector3i& v) {
    // 21 bits a coordinate: +-1M voxels, far beyond a depth camera's range at any cell size here.
    auto bits = [](int c) { return std::int64_t(c & 0x1FFFFF); };
    return bits(v.x()) | (bits(v.y()) << 21) | (bits(v.z()) << 42);
  }
  float cell_ = 1.0f;
  std::unordered_set<std::int64_t> keys_;
};

// Seeds: one pixel in kSeedSpacing per row and column (each seed is an object click, which
// costs a disc search over the graph); from the object's points at least kSeedInset pixels
// inside its outline (its rim, where it meets the floor or an occluder, seeds nothing).
constexpr int kSeedSpacing = 4;
constexpr int kSeedInset = 4;

}  // namespace

struct ObjectFollower::Evidence {
  VoxelSet voxels;
  VoxelSet inner;  // the last inner points, voxels such that "near" is within seed_reach
};

ObjectFollower::ObjectFollower(const PixelRect& first_rect, const Parameters& parameters,
                               const FollowParameters& follow)
    : follow_(follow),
      followed_parameters_(parameters),
      rect_(first_rect),
      evidence_(std::make_unique<Evidence>()) {
  followed_parameters_.frustum.depth_reach = 0.0;
  followed_parameters_.frustum.hidden_reach = 0.0;
  auto require = [](bool valid, const char* what) {
    if (!valid) throw Error(std::string("follow parameters: ") + what);
  };
  require(follow.box_margin >= 0.0, "box_margin must be >= 0");
  require(follow.gate_margin >= 0.0, "gate_margin must be >= 0");
  require(follow.min_kept >= 0.0 && follow.min_kept <= 1.0, "min_kept must lie in [0, 1]");
  require(follow.reach > 0.0 && std::isfinite(follow.reach), "reach must be > 0 and finite");
  require(follow.seed_core > 0.0 && std::isfinite(follow.seed_core),
          "seed_core must be > 0 and finite");
  require(follow.whole_view >= 0.0 && follow.whole_view <= 1.0, "whole_view must lie in [0, 1]");
  require(follow.seed_reach >= 0.0 && std::isfinite(follow.seed_reach),
          "seed_reach must be >= 0 and finite");
  segmenter_.setParameters(parameters);
}

ObjectFollower::~ObjectFollower() = default;

const FollowStep& ObjectFollower::next(const OrganizedFrameSegmenter::FrameView& frame,
                                       const PinholeCamera& camera) {
  if (frame_width_ == 0) {
    frame_width_ = frame.width, frame_height_ = frame.height;
  } else if (frame.width != frame_width_ || frame.height != frame_height_) {
    throw Error("the frame is " + std::to_string(frame.width) + " x " +
                std::to_string(frame.height) + " where the first frame was " +
                std::to_string(frame_width_) + " x " + std::to_string(frame_height_) +
                ": the frames followed must all have one size");
  }
  FollowStep& step = step_;
  step.hidden = false;
  step.reason.clear();
  step.box = clippedPixelBox(camera, rect_);
  if (object_points_.empty()) {
    step.cut = segmenter_.segment(frame, step.box, {});
    ++frames_;
    if (std::find(step.cut.mask.begin(), step.cut.mask.end(), 1) != step.cut.mask.end()) {
      remember(frame, camera);
      segmenter_.setParameters(followed_parameters_);  // the later boxes are the follower's
    }
    return step;
  }

  // The cut among the points that can be the object: first those within the object's reach of
  // its centre; when that cut is something else (a nearer object within reach that fills the
  // box better), those near the object's last points alone.
  const std::size_t n = std::size_t(frame.width) * std::size_t(frame.height);
  const float gate_radius = float(1.0 + follow_.gate_margin) * size_;
  const auto within_reach = [&](const Eigen::Vector3f& p) {
    return (p - centre_).norm() <= gate_radius;
  };
  const auto near_last = [&](const Eigen::Vector3f& p) { return evidence_->voxels.near(p); };
  std::string reason;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const PixelRect& r = step.box.rect;
    gate_.assign(n, 0);
    std::size_t in_box = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f p = frame.point(i);
      if (!p.allFinite() || !(attempt == 0 ? within_reach(p) : near_last(p))) continue;
      gate_[i] = 1;
      const double u = double(i % std::size_t(frame.width));
      const double v = double(i / std::size_t(frame.width));
      in_box += u >= r.u_min && u <= r.u_max && v >= r.v_min && v <= r.v_max;
    }
    if (in_box == 0) {
      reason = "no point in the box lies near the object as last seen";
      break;
    }
    seeds_.clear();
    if (follow_.seed_reach > 0.0 && !inner_points_.empty()) {
      seeds_.assign(n, 0);
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t u = i % std::size_t(frame.width), v = i / std::size_t(frame.width);
        if (!gate_[i] || u % kSeedSpacing || v % kSeedSpacing) continue;
        seeds_[i] = evidence_->inner.near(frame.point(i));
      }
    }
    step.cut = segmenter_.segment(frame, step.box, gate_, seeds_);
    std::size_t object = 0, kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!step.cut.mask[i]) continue;
      ++object;
      kept += near_last(frame.point(i));
    }
    // The solver's fallback for a box its cut left empty is the box's region: for a box made
    // from the object's last pixels, that is the neighbours and the floor around where it was.
    const bool fell_back =
        follow_.refuse_fallback && step.cut.segmentation.fallback.rfind("empty: ", 0) == 0;
    if (object > 0 && !fell_back && double(kept) >= follow_.min_kept * double(object)) {
      ++frames_;
      remember(frame, camera);
      return step;
    }
    reason = object == 0 || fell_back
                 ? "the cut found no object in the box"
                 : "the cut lies away from the object as last seen (" + std::to_string(kept) +
                       " of " + std::to_string(object) + " points near it)";
  }
  // Hidden: nothing of the frame is the object; the next frame looks where it was last seen.
  ++frames_;
  step.hidden = true;
  step.reason = reason;
  step.cut.mask.assign(n, 0);
  step.cut.object_triangles.clear();
  step.cut.segmentation.labels.assign(step.cut.segmentation.labels.size(), 0);
  step.cut.segmentation.object_nodes = 0;
  return step;
}

void ObjectFollower::remember(const OrganizedFrameSegmenter::FrameView& frame,
                              const PinholeCamera& camera) {
  const std::vector<std::uint8_t>& mask = step_.cut.mask;
  object_points_.clear();
  int u_min = std::numeric_limits<int>::max(), v_min = u_min, u_max = -1, v_max = -1;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    const Eigen::Vector3f p = frame.point(i);
    object_points_.push_back(p);
    sum += p.cast<double>();
    const int u = int(i % std::size_t(frame.width)), v = int(i / std::size_t(frame.width));
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
    v_min = std::min(v_min, v), v_max = std::max(v_max, v);
  }
  centre_ = (sum / double(object_points_.size())).cast<float>();
  radius_ = 0.0f;
  for (const Eigen::Vector3f& p : object_points_) radius_ = std::max(radius_, (p - centre_).norm());
  evidence_->voxels.assign(object_points_, float(follow_.reach) * std::max(radius_, 1e-6f));
  if (follow_.seed_reach > 0.0) {
    // Inner: the pixels kSeedInset away along both axes are object too. A VoxelSet's "near" is
    // at most 2 sqrt(3) cells, so cells of seed_reach / (2 sqrt(3)) radii keep seeds within it.
    inner_points_.clear();
    const int W = frame.width, H = frame.height;
    auto object = [&](int u, int v) {
      return u >= 0 && v >= 0 && u < W && v < H && mask[std::size_t(v) * W + u];
    };
    for (std::size_t i = 0; i < mask.size(); ++i) {
      const int u = int(i % std::size_t(W)), v = int(i / std::size_t(W));
      if (mask[i] && object(u - kSeedInset, v) && object(u + kSeedInset, v) &&
          object(u, v - kSeedInset) && object(u, v + kSeedInset) &&
          (frame.point(i) - centre_).norm() <= follow_.seed_core * radius_)
        inner_points_.push_back(frame.point(i));
    }
    evidence_->inner.assign(inner_points_, float(follow_.seed_reach / (2.0 * std::sqrt(3.0))) *
                                               std::max(radius_, 1e-6f));
  }
  // Whole: about as large as the object has been seen (a view much larger took a neighbour).
  const bool first = size_ == 0.0f;
  const bool whole =
      first || (radius_ >= follow_.whole_view * size_ && follow_.whole_view * radius_ <= size_);
  const bool partial = !first && radius_ < follow_.whole_view * size_;
  size_ = std::max(size_, radius_);
  // The margin is a share of the object's size as known (its widest view, in metres), not only
  // as visible now: an object coming out from behind another grows faster than its visible part.
  const double z = std::max(double(centre_.z()), 1e-6);
  width_ = std::max(width_, (u_max - u_min + 1) * z / camera.fx);
  height_ = std::max(height_, (v_max - v_min + 1) * z / camera.fy);
  const double du =
      follow_.box_margin * std::max(double(u_max - u_min + 1), width_ * camera.fx / z);
  const double dv =
      follow_.box_margin * std::max(double(v_max - v_min + 1), height_ * camera.fy / z);
  // A part of the object out of view now (coming back from behind another, or leaving) is
  // where the whole object last was: a box of the visible part alone would cut it tight, the
  // cut in a tight box keeps only the part (the refinement collapses there) and the box would
  // grow back by its margin a frame.
  double u0 = u_min, v0 = v_min, u1 = u_max, v1 = v_max;
  if (follow_.whole_view > 0.0 && whole) {
    whole_rect_ = {u0, v0, u1, v1};
  } else if (follow_.whole_view > 0.0 && partial && whole_rect_.u_max >= whole_rect_.u_min) {
    u0 = std::min(u0, whole_rect_.u_min), v0 = std::min(v0, whole_rect_.v_min);
    u1 = std::max(u1, whole_rect_.u_max), v1 = std::max(v1, whole_rect_.v_max);
  }
  rect_ = clipToImage({u0 - du, v0 - dv, u1 + du, v1 + dv}, camera);
}

}  // namespace grabcut3d
