// OpenNI2 recordings: frames written by writeOniRecording play back through OpenNI2's OniFile
// driver (playOpenNI2) as the organized clouds they came from, every time and to the frame a
// caller stops at; a live source without a device is a clear error.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/oni_recording.h"
#include "grabcut3d/synthetic/synthetic_frame.h"

namespace grabcut3d {
namespace {

/// `count` rendered frames of a generated scene turning about its first object, written as a
/// recording to a temporary file (removed with the struct).
struct Recording {
  std::vector<SyntheticFrame> rendered;
  std::string path;
  explicit Recording(int count, bool colour = true) {
    SyntheticSceneSpec spec;
    spec.target_faces = 20000;
    spec.num_objects = 2;
    spec.seed = 3;
    const SyntheticScene scene = generateSyntheticScene(spec);
    const SyntheticObject& object = scene.objects.front();
    std::vector<DepthColourFrame> frames;
    for (int k = 0; k < count; ++k) {
      rendered.push_back(renderSyntheticFrame(
          scene, orbitCamera(object.loose_box.camera, object.centre, 0.1 * k), 1.0, 5 + k));
      DepthColourFrame& frame = frames.emplace_back();
      frame.width = 640, frame.height = 480;
      frame.depth_mm = rendered.back().depth_mm;
      for (const auto& rgb : rendered.back().rgb)
        if (colour) frame.rgb.insert(frame.rgb.end(), rgb.begin(), rgb.end());
    }
    path = (std::filesystem::temp_directory_path() /
            ("grabcut3d_test_" + std::to_string(::getpid()) + ".oni"))
               .string();
    writeOniRecording(path, frames, kinectCamera());
  }
  ~Recording() { std::remove(path.c_str()); }
};

TEST(OniRecording, GeneratedFramesPlayBackThroughOpenNI2) {
  const Recording recording(3);
  const std::vector<SyntheticFrame>& rendered = recording.rendered;
  const std::string& path = recording.path;
  std::vector<std::size_t> seen;
  playOpenNI2(path, [&](std::size_t k, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                        const PinholeCamera& camera) {
    seen.push_back(k);
    EXPECT_NEAR(camera.fx, 525.0, 1e-3);  // from the recorded field of view
    EXPECT_EQ(camera.cx, 319.5);
    EXPECT_EQ(cloud.width, 640u);
    EXPECT_EQ(cloud.height, 480u);
    if (k >= rendered.size() || cloud.size() != 640u * 480u) return false;
    // The cloud of frame k is frame k: depth to the millimetre, PCL's back-projection with the
    // focal length of the recorded field of view (525), and the colours.
    const pcl::PointCloud<pcl::PointXYZRGBA> expected = syntheticFrameCloud(rendered[k]);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto &a = cloud[i], &b = expected[i];
      if (std::isnan(b.z)) {
        wrong += !std::isnan(a.z);
        continue;
      }
      wrong += !(std::abs(a.z - b.z) < 1e-6 && std::abs(a.x - b.x) < 1e-4 &&
                 std::abs(a.y - b.y) < 1e-4 && a.r == b.r && a.g == b.g && a.b == b.b);
    }
    EXPECT_EQ(wrong, 0u) << "frame " << k;
    return true;
  });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2}));
}

// Played again and again in one process, stopped at a different frame each time: the frames are
// the same every time, in order, and none comes after the caller stops.
TEST(OniRecording, PlaysTheSameFramesEveryTimeAndStopsWhereTheCallerStops) {
  const Recording recording(4);
  std::vector<double> depth_sums(4, -1.0);
  for (std::size_t play = 0; play < 8; ++play) {
    const std::size_t last = play % 4;
    std::vector<std::size_t> seen;
    playOpenNI2(recording.path, [&](std::size_t k, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                    const PinholeCamera&) {
      seen.push_back(k);
      double sum = 0;
      for (const auto& p : cloud)
        if (std::isfinite(p.z)) sum += p.z + p.r;
      if (k < depth_sums.size()) {
        if (depth_sums[k] < 0) depth_sums[k] = sum;
        EXPECT_EQ(sum, depth_sums[k]) << "play " << play << ", frame " << k;
      }
      return k < last;
    });
    std::vector<std::size_t> expected(last + 1);
    for (std::size_t k = 0; k <= last; ++k) expected[k] = k;
    EXPECT_EQ(seen, expected) << "play " << play;
  }
  // Consecutive frames differ (the camera turns), so equal sums are the same frame.
  EXPECT_NE(depth_sums[0], depth_sums[1]);
}

// In real time a frame that comes while the caller works on another is skipped: a caller that
// takes 200 ms a frame (six frame periods at 30 fps) sees frame 0, then frames at least five
// apart; every frame is delivered and counted. Only lower bounds on the gaps are asserted, which
// a loaded machine cannot break (it makes them wider).
TEST(OniRecording, InRealTimeFramesThatComeDuringWorkAreSkippedAndCounted) {
  const Recording recording(30);
  std::vector<std::size_t> seen;
  OpenNI2Playback playback;
  playback.real_time = true;
  playOpenNI2(
      recording.path,
      [&](std::size_t k, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const PinholeCamera&) {
        seen.push_back(k);
        EXPECT_EQ(cloud.header.seq, k);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        return true;
      },
      &playback);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), 0u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i] - seen[i - 1], 5u);
  EXPECT_EQ(playback.frames_delivered, 30u);
  EXPECT_EQ(playback.frames_skipped, 30u - seen.size());
  EXPECT_LE(seen.size(), 30u / 5 + 1);

  // As fast as taken: every frame, none skipped.
  OpenNI2Playback every;
  std::size_t handed = 0;
  playOpenNI2(
      recording.path,
      [&](std::size_t k, const pcl::PointCloud<pcl::PointXYZRGBA>&, const PinholeCamera&) {
        EXPECT_EQ(k, handed++);
        return true;
      },
      &every);
  EXPECT_EQ(handed, 30u);
  EXPECT_EQ(every.frames_delivered, 30u);
  EXPECT_EQ(every.frames_skipped, 0u);
}

// A depth-only camera's recording: the same points, black, every frame.
TEST(OniRecording, DepthOnlyRecordingsPlayWithBlackPoints) {
  const Recording recording(2, false);
  std::size_t frames = 0;
  playOpenNI2(recording.path, [&](std::size_t k, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                  const PinholeCamera&) {
    ++frames;
    if (k >= recording.rendered.size() || cloud.size() != 640u * 480u) return false;
    const pcl::PointCloud<pcl::PointXYZRGBA> expected = syntheticFrameCloud(recording.rendered[k]);
    std::size_t wrong = 0, coloured = 0, valid = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto &a = cloud[i], &b = expected[i];
      coloured += a.r != 0 || a.g != 0 || a.b != 0;
      if (std::isnan(b.z)) {
        wrong += !std::isnan(a.z);
        continue;
      }
      ++valid;
      wrong += !(std::abs(a.z - b.z) < 1e-6 && std::abs(a.x - b.x) < 1e-4);
    }
    EXPECT_EQ(wrong, 0u) << "frame " << k;
    EXPECT_EQ(coloured, 0u) << "frame " << k;
    EXPECT_GT(valid, cloud.size() / 2) << "frame " << k;
    return true;
  });
  EXPECT_EQ(frames, 2u);
}

TEST(OniRecording, MissingRecordingsAndAbsentDevicesAreClearErrors) {
  try {
    playOpenNI2("/nonexistent/capture.oni",
                [](std::size_t, const auto&, const auto&) { return true; });
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("capture.oni"), std::string::npos) << error.what();
  }
  // This machine has no sensor attached (CI never has one): the live source says so.
  try {
    playOpenNI2("", [](std::size_t, const auto&, const auto&) { return false; });
    GTEST_SKIP() << "an OpenNI2 device is attached: the no-device error cannot be checked";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("no OpenNI2 device is attached"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(writeOniRecording("/tmp/x.oni", {}, kinectCamera()), Error);
  // Colour on some frames only: which of them is not like frame 0 is named.
  DepthColourFrame with_colour, without_colour;
  with_colour.width = without_colour.width = 2, with_colour.height = without_colour.height = 1;
  with_colour.depth_mm = without_colour.depth_mm = {500, 600};
  with_colour.rgb = {1, 2, 3, 4, 5, 6};
  try {
    writeOniRecording("/tmp/x.oni", {with_colour, without_colour}, kinectCamera(2, 1));
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("frame 1 is not a 2 x 1 depth and RGB frame"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace grabcut3d
