// Following an object through organized frames (object_follower.h): on a generated recording
// whose camera turns about the object until a nearer object hides it and then shows it again,
// the follower reports it hidden while it is, takes no other object for it, and finds it again;
// its first frame is the organized segmenter's cut; the same frames give the same masks; an
// object coming back partly from behind a nearer one is found whole within a frame or two (the
// box covers its last whole view).

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/object_follower.h"
#include "grabcut3d/synthetic/synthetic_frame.h"
#include "grabcut3d/synthetic/synthetic_scene.h"

namespace grabcut3d {
namespace {

using Frame = pcl::PointCloud<pcl::PointXYZRGBA>;

/// `grabcut3d generate --frames N --seed S`'s recording (its default scene): object 1 seen by its
/// box camera turned about it by 4 degrees a frame. Seed 1: object 2, nearer, hides it wholly
/// from frame 38 to 53. Seed 6: a nearer object hides its body (not its lid) from frame 52 and
/// shows it again from 55 to 64.
struct Recording {
  explicit Recording(std::uint32_t seed = 1) : seed(seed), scene(sceneOf(seed)) {}
  static SyntheticScene sceneOf(std::uint32_t seed) {
    SyntheticSceneSpec spec;
    spec.seed = seed;
    return generateSyntheticScene(spec);
  }
  std::uint32_t seed;
  SyntheticScene scene;
  struct View {
    Frame cloud;
    std::vector<std::uint8_t> truth;  // per pixel: object 1
    PinholeCamera camera;             // the sensor's: the cloud is in its coordinates
  };
  View frame(int k) const {
    const SyntheticObject& target = scene.objects.front();
    View view;
    const PinholeCamera orbit =
        orbitCamera(target.loose_box.camera, target.centre, k * 4.0 * M_PI / 180.0);
    const SyntheticFrame rendered = renderSyntheticFrame(scene, orbit, 1.0, seed + k);
    view.camera = orbit;
    view.camera.world_to_camera.setIdentity();
    view.cloud = syntheticFrameCloud(rendered);
    view.truth.resize(rendered.labels.size());
    for (std::size_t i = 0; i < view.truth.size(); ++i) view.truth[i] = rendered.labels[i] == 1;
    return view;
  }
};

std::size_t count(const std::vector<std::uint8_t>& mask) {
  return std::size_t(std::count(mask.begin(), mask.end(), 1));
}

double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) both += a[i] && b[i], either += a[i] || b[i];
  return either ? double(both) / double(either) : 1.0;
}

/// The box a user draws around the truth's pixels in `view` (their bounds + 15% per side).
PixelRect userRect(const Recording::View& view) {
  const int width = view.camera.width;
  int u0 = width, v0 = view.camera.height, u1 = -1, v1 = -1;
  for (std::size_t i = 0; i < view.truth.size(); ++i) {
    if (!view.truth[i]) continue;
    const int u = int(i % width), v = int(i / width);
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  return boxAroundPixels(view.camera, u0, v0, u1, v1, 0.15).rect;
}

TEST(ObjectFollower, AnObjectHiddenByANearerOneIsReportedHiddenAndFoundAgain) {
  const Recording recording;
  const Recording::View first = recording.frame(30);
  ObjectFollower follower(userRect(first), Parameters{});
  int hidden_frames = 0, found_again = -1;
  for (int k = 30; k <= 62; ++k) {
    const Recording::View view = k == 30 ? first : recording.frame(k);
    const FollowStep& step = follower.next(view.cloud, view.camera);
    const std::size_t truth = count(view.truth);
    SCOPED_TRACE("frame " + std::to_string(k) + ": " + std::to_string(truth) +
                 " object pixels, found " + std::to_string(count(step.cut.mask)) +
                 (step.hidden ? ", hidden: " + step.reason : std::string()));
    if (truth == 0) {
      // Wholly hidden: nothing else (the nearer object, the floor) is taken for it.
      EXPECT_TRUE(step.hidden);
      EXPECT_FALSE(step.reason.empty());
      EXPECT_EQ(count(step.cut.mask), 0u);
      ++hidden_frames;
    } else if (hidden_frames > 0 && found_again < 0 && !step.hidden) {
      found_again = k;
    }
    if (truth >= 2000) EXPECT_GE(iou(step.cut.mask, view.truth), 0.85);
    if (!step.hidden) EXPECT_GT(count(step.cut.mask), 0u);
  }
  EXPECT_EQ(hidden_frames, 16);  // frames 38 to 53
  EXPECT_GE(found_again, 54);
  EXPECT_LE(found_again, 56);
}

// Without the whole view (whole_view 0) the box is the lid's plus a margin, the cut in it keeps
// little more than the lid, and the box grows back by its margin a frame: 0.38-0.58 for nine
// frames (docs/evaluation.md).
TEST(ObjectFollower, AnObjectComingBackPartlyFromBehindANearerOneIsFoundWhole) {
  const Recording recording(6);
  std::vector<Recording::View> views;
  for (int k = 46; k <= 64; ++k) views.push_back(recording.frame(k));
  auto follow = [&](double whole_view) {
    FollowParameters parameters;
    parameters.whole_view = whole_view;
    parameters.refuse_fallback = true;
    ObjectFollower follower(userRect(views.front()), Parameters{}, parameters);
    std::vector<double> ious;
    for (const auto& view : views) {
      const FollowStep& step = follower.next(view.cloud, view.camera);
      EXPECT_FALSE(step.hidden) << step.reason;
      ious.push_back(iou(step.cut.mask, view.truth));
    }
    return ious;
  };
  const std::vector<double> whole = follow(0.9);  // the rule at the setting evaluated
  const std::vector<double> part = follow(0.0);
  double whole_sum = 0.0, part_sum = 0.0;
  for (std::size_t j = 0; j < views.size(); ++j) {
    const int k = 46 + int(j);
    SCOPED_TRACE("frame " + std::to_string(k) + ": " + std::to_string(count(views[j].truth)) +
                 " object pixels, IoU " + std::to_string(whole[j]) + " (without the whole view " +
                 std::to_string(part[j]) + ")");
    // Frames 56-64: the body back in view (frame 55 still cuts the lid's box).
    if (k >= 57) EXPECT_GE(whole[j], 0.85);
    if (k >= 56) whole_sum += whole[j], part_sum += part[j];
  }
  EXPECT_GT(whole_sum, part_sum + 2.0);  // nine frames: more than 0.2 a frame better
}

// The frustum's depth reach, when the user sets one, bounds the first frame's cut, the user's box;
// the later boxes come from the object's last pixels, which after the partial views of frames 52-62
// frame a part of it (seed 6: the lid), and a reach measured from that part cut the body off
// when it came back (frames 63-68: 0.00-0.68 with the reach kept, docs/evaluation.md). The gate
// around the object's last extent bounds those cuts instead.
TEST(ObjectFollower, LaterFramesAreBoundByTheObjectNotByTheDepthReach) {
  const Recording recording(6);
  Parameters parameters;
  parameters.frustum.depth_reach = 2.0;  // the user's: the first cut keeps it
  const Recording::View first = recording.frame(0);
  ObjectFollower follower(userRect(first), parameters);
  for (int k = 0; k <= 68; ++k) {
    const Recording::View view = k == 0 ? first : recording.frame(k);
    const FollowStep& step = follower.next(view.cloud, view.camera);
    SCOPED_TRACE("frame " + std::to_string(k) + ": " + std::to_string(count(view.truth)) +
                 " object pixels, found " + std::to_string(count(step.cut.mask)));
    if (k >= 65) EXPECT_GE(iou(step.cut.mask, view.truth), 0.9);
  }
}

// A depth frame seen from its own sensor hides nothing, so the hidden reach leaves its box's F
// and cut as they are. Seed 12's first frame (object 1 seen end on behind a nearer sphere) has
// long silhouettes: a depth buffer that took a cell's nearest depth alone for "hidden" dropped
// the far side of each (97 faces of F here; with the follow script's box the faces dropped, hard
// background amid the object, left 63 of its 5,601 pixels, and the follower lost it).
TEST(ObjectFollower, TheHiddenReachHidesNothingOfADepthFrame) {
  const Recording recording(12);
  const Recording::View first = recording.frame(0);
  OrganizedFrameSegmenter segmenter;
  Parameters none;
  none.frustum.hidden_reach = 0.0;
  segmenter.setParameters(none);
  const OrganizedFrameResult whole = segmenter.segment(first.cloud, userRect(first), first.camera);
  ASSERT_GT(iou(whole.mask, first.truth), 0.9);
  Parameters hidden;
  hidden.frustum.hidden_reach = 1.0;
  segmenter.setParameters(hidden);
  const OrganizedFrameResult& reached =
      segmenter.segment(first.cloud, userRect(first), first.camera);
  EXPECT_EQ(reached.segmentation.initial_foreground, whole.segmentation.initial_foreground);
  EXPECT_EQ(reached.mask, whole.mask);
}

TEST(ObjectFollower, TheFirstFrameIsTheSegmentersCutAndTheSameFramesGiveTheSameMasks) {
  const Recording recording;
  const std::vector<Recording::View> views = {recording.frame(0), recording.frame(1),
                                              recording.frame(2)};
  const PixelRect rect = userRect(views[0]);
  OrganizedFrameSegmenter segmenter;
  const std::vector<std::uint8_t> alone =
      segmenter.segment(views[0].cloud, rect, views[0].camera).mask;
  std::vector<std::vector<std::uint8_t>> masks[2];
  for (auto& run : masks) {
    ObjectFollower follower(rect, Parameters{});
    for (const auto& view : views) run.push_back(follower.next(view.cloud, view.camera).cut.mask);
    EXPECT_EQ(follower.frames(), views.size());
    EXPECT_FALSE(follower.objectPoints().empty());
  }
  EXPECT_EQ(masks[0][0], alone);
  EXPECT_EQ(masks[0], masks[1]);
  for (std::size_t k = 0; k < views.size(); ++k)
    EXPECT_GE(iou(masks[0][k], views[k].truth), 0.9) << "frame " << k;
}

TEST(ObjectFollower, BadParametersAndBadFirstBoxesAreNamedErrors) {
  auto refused = [](FollowParameters follow, const char* name) {
    try {
      ObjectFollower follower({0, 0, 10, 10}, Parameters{}, follow);
      ADD_FAILURE() << name << " was accepted";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
    }
  };
  FollowParameters follow;
  follow.box_margin = -0.1;
  refused(follow, "box_margin");
  follow = {};
  follow.min_kept = 1.5;
  refused(follow, "min_kept");
  follow = {};
  follow.reach = 0.0;
  refused(follow, "reach");
  follow = {};
  follow.gate_margin = std::nan("");
  refused(follow, "gate_margin");
  follow = {};
  follow.whole_view = 1.5;
  refused(follow, "whole_view");
  follow = {};
  follow.seed_reach = -1.0;
  refused(follow, "seed_reach");

  const Recording recording;
  const Recording::View view = recording.frame(0);
  ObjectFollower outside({700, 10, 800, 100}, Parameters{});
  EXPECT_THROW(outside.next(view.cloud, view.camera), Error);
  EXPECT_EQ(outside.frames(), 0u);

  // A frame of another size after the first: an error naming both sizes.
  ObjectFollower follower(userRect(view), Parameters{});
  follower.next(view.cloud, view.camera);
  pcl::PointCloud<pcl::PointXYZRGBA> small(320, 240);
  PinholeCamera camera = view.camera;
  camera.width = 320, camera.height = 240;
  try {
    follower.next(small, camera);
    ADD_FAILURE() << "a frame of another size was followed";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("320 x 240 where the first frame was 640 x 480"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace grabcut3d
