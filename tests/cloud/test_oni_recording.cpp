// OpenNI2 recordings: frames written by writeOniRecording play back through OpenNI2's OniFile
// driver and pcl::io::OpenNI2Grabber (playOpenNI2) as the organized clouds they came from; a
// live source without a device is a clear error.

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "grabcut3d/error.h"
#include "grabcut3d/frame_camera.h"
#include "grabcut3d/oni_recording.h"
#include "grabcut3d/synthetic_frame.h"

namespace grabcut3d {
namespace {

TEST(OniRecording, GeneratedFramesPlayBackThroughTheOpenNI2Grabber) {
  SyntheticSceneSpec spec;
  spec.target_faces = 20000;
  spec.num_objects = 2;
  spec.seed = 3;
  const SyntheticScene scene = generateSyntheticScene(spec);
  const SyntheticObject& object = scene.objects.front();
  std::vector<SyntheticFrame> rendered;
  std::vector<DepthColourFrame> frames;
  for (int k = 0; k < 3; ++k) {
    rendered.push_back(renderSyntheticFrame(
        scene, orbitCamera(object.loose_box.camera, object.centre, 0.1 * k), 1.0, 5 + k));
    DepthColourFrame& frame = frames.emplace_back();
    frame.width = 640, frame.height = 480;
    frame.depth_mm = rendered.back().depth_mm;
    for (const auto& rgb : rendered.back().rgb)
      frame.rgb.insert(frame.rgb.end(), rgb.begin(), rgb.end());
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("grabcut3d_test_" + std::to_string(::getpid()) + ".oni"))
                               .string();
  writeOniRecording(path, frames, kinectCamera());

  std::vector<std::size_t> seen;
  playOpenNI2(path, [&](std::size_t k, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                        const PinholeCamera& camera) {
    seen.push_back(k);
    EXPECT_NEAR(camera.fx, 525.0, 1e-3);  // from the recorded field of view
    EXPECT_EQ(camera.cx, 319.5);
    EXPECT_EQ(cloud.width, 640u);
    EXPECT_EQ(cloud.height, 480u);
    if (k >= frames.size() || cloud.size() != 640u * 480u) return false;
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
  std::remove(path.c_str());
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2}));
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
}

}  // namespace
}  // namespace grabcut3d
