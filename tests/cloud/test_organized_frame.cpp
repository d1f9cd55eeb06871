// The organized-frame path (organized_frame.h): the labels, object faces and pixel mask of the
// whole-frame path (organizedPolygonMesh, then GrabCut3DMesh with the sensor camera's box) on
// every object of every OSD frame, on a generated frame, with a camera that is not the
// frame's, and with a validity mask; buffers reused across frames; bad rectangles refused.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>

#include <gtest/gtest.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/organized_frame.h"
#include "grabcut3d/cloud/organized_mesh.h"
#include "grabcut3d/evaluation/label_transfer.h"
#include "grabcut3d/evaluation/prompt_protocol.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/synthetic/synthetic_frame.h"

namespace grabcut3d {
namespace {

using Frame = pcl::PointCloud<pcl::PointXYZRGBA>;

/// Today's path on one frame: its whole-frame mesh (with `valid` as organizedMeshArrays'
/// mask), kept for several boxes.
class WholeFramePath {
 public:
  explicit WholeFramePath(const Frame& frame, const std::vector<std::uint8_t>& valid = {})
      : mesh_(std::make_shared<pcl::PolygonMesh>(organizedPolygonMesh(frame, valid))),
        arrays_(meshArraysFromPolygonMesh(*mesh_)) {
    grabcut_.setInputMesh(mesh_);
  }
  void setParameters(const Parameters& parameters) { grabcut_.setParameters(parameters); }
  /// The object's faces, as three pixels each, and the pixel mask.
  void segment(const BoxPrompt& box, std::vector<std::int32_t>& triangles,
               std::vector<std::uint8_t>& mask) {
    grabcut_.setBoxes({box});
    pcl::PointIndices faces;
    grabcut_.segment(faces);
    triangles.clear();
    for (const int f : faces.indices)
      for (const auto v : mesh_->polygons[f].vertices) triangles.push_back(std::int32_t(v));
    mask = vertexMaskFromFaces(arrays_, grabcut_.getResult().labels);
  }
  const SegmentationResult& result() const { return grabcut_.getResult(); }

 private:
  std::shared_ptr<pcl::PolygonMesh> mesh_;
  MeshArrays arrays_;
  GrabCut3DMesh grabcut_;
};

/// The eval's path (apps/eval: suite_osd.cpp's scene, method_grabcut3d.cpp before the
/// organized-frame path): the whole frame's face graph, masked, and GrabCutSolver on all of it.
class WholeGraphPath {
 public:
  WholeGraphPath(const Frame& frame, const std::vector<std::uint8_t>& valid)
      : mesh_(organizedMeshArrays(frame, valid)),
        graph_(std::make_shared<const SurfaceGraph>(buildFaceGraph(mesh_))) {}
  void setParameters(const Parameters& parameters) { parameters_ = parameters; }
  void segment(const BoxPrompt& box, std::vector<std::int32_t>& triangles,
               std::vector<std::uint8_t>& mask) {
    result_ = GrabCutSolver(graph_, parameters_).segment(Prompt::ofBoxes({box}));
    triangles.clear();
    for (std::int32_t f = 0; f < mesh_.numFaces(); ++f)
      if (result_.labels[f])
        for (std::int64_t k = mesh_.face_offsets[f]; k < mesh_.face_offsets[f + 1]; ++k)
          triangles.push_back(mesh_.face_vertices[k]);
    mask = vertexMaskFromFaces(mesh_, result_.labels);
  }
  const SegmentationResult& result() const { return result_; }

 private:
  MeshArrays mesh_;
  std::shared_ptr<const SurfaceGraph> graph_;
  Parameters parameters_;
  SegmentationResult result_;
};

/// Compares the two paths on one box; returns the object's pixel count.
template <typename WholeFramePath>
std::int64_t expectSameLabels(WholeFramePath& whole, OrganizedFrameSegmenter& frames,
                              const Frame& frame, const BoxPrompt& box,
                              const std::vector<std::uint8_t>& valid, const std::string& what) {
  std::vector<std::int32_t> triangles;
  std::vector<std::uint8_t> mask;
  whole.segment(box, triangles, mask);
  const OrganizedFrameResult& result = frames.segment(frame, box, valid);
  EXPECT_EQ(result.segmentation.initial_foreground, whole.result().initial_foreground) << what;
  EXPECT_EQ(result.segmentation.iterations, whole.result().iterations) << what;
  EXPECT_EQ(result.segmentation.fallback, whole.result().fallback) << what;
  EXPECT_EQ(result.object_triangles, triangles) << what;
  EXPECT_EQ(result.mask, mask) << what;
  return std::count(mask.begin(), mask.end(), 1);
}

/// The OSD frames with their objects' boxes, made as grabcut3d_eval's OSD suite makes them
/// (apps/eval/suite_osd.cpp): the object's pixel rectangle enlarged by 15% of its size per
/// side, clipped to the image, in the sensor's camera.
struct OsdFrame {
  std::string name;
  Frame frame;
  std::vector<std::uint8_t> valid;  // finite and labelled, the suite's mask
  std::vector<BoxPrompt> boxes;     // one per object
  std::vector<BoxPrompt> depth;     // the same limited to the object's depth range + 15%
};

OsdFrame loadOsdFrame(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZRGBL> labelled;
  if (pcl::io::loadPCDFile(path, labelled) != 0) throw Error(path + ": not readable");
  OsdFrame osd;
  osd.name = std::filesystem::path(path).stem().string();
  pcl::copyPointCloud(labelled, osd.frame);
  const std::size_t n = labelled.size();
  osd.valid.assign(n, 0);
  std::map<int, std::array<int, 4>> extent;        // object -> u_min, v_min, u_max, v_max
  std::map<int, std::pair<double, double>> depth;  // object -> z_min, z_max
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = labelled[i];
    osd.valid[i] = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.label != 0;
    if (!osd.valid[i] || p.label / 10 < 2) continue;
    const int u = int(i % 640), v = int(i / 640);
    auto [at, added] = extent.try_emplace(int(p.label / 10) - 1, std::array<int, 4>{u, v, u, v});
    auto& e = at->second;
    e = {std::min(e[0], u), std::min(e[1], v), std::max(e[2], u), std::max(e[3], v)};
    auto [z, first] = depth.try_emplace(int(p.label / 10) - 1, p.z, p.z);
    z->second = {std::min(z->second.first, double(p.z)), std::max(z->second.second, double(p.z))};
  }
  for (const auto& [object, e] : extent) {
    BoxPrompt box = boxAroundPixels(kinectCamera(640, 480), e[0], e[1], e[2], e[3], 0.15);
    osd.boxes.push_back(box);
    const auto [z_min, z_max] = depth.at(object);
    box.depth = std::make_pair(std::max(0.0, z_min - 0.15 * (z_max - z_min)),
                               z_max + 0.15 * (z_max - z_min));
    osd.depth.push_back(box);
  }
  return osd;
}

std::vector<std::string> osdFiles() {
  const std::string folder = std::string(GRABCUT3D_SHARED_DATASETS) + "/osd";
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(folder)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".pcd") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Every OSD frame with ground truth, in six shards (frames k, k + 6, ...) so that each ctest
// case stays near 10 s (about 130 s under the sanitizers on a loaded machine, within ctest's 300).
constexpr int kOsdShards = 6;
class OrganizedFrameOsd : public ::testing::TestWithParam<int> {};

TEST_P(OrganizedFrameOsd, EqualsTheWholeFramePathOnEveryObject) {
  const std::vector<std::string> files = osdFiles();
  if (files.empty())
    GTEST_SKIP() << GRABCUT3D_SHARED_DATASETS
                 << "/osd is absent: the OSD Kinect frames are not available here";
  OrganizedFrameSegmenter frames;  // one for every frame: its buffers are reused
  std::int64_t objects = 0, frames_with_objects = 0, object_pixels = 0;
  for (std::size_t f = std::size_t(GetParam()); f < files.size(); f += kOsdShards) {
    const OsdFrame osd = loadOsdFrame(files[f]);
    if (osd.boxes.empty()) continue;
    ++frames_with_objects;
    WholeFramePath whole(osd.frame);  // capture's path: no mask
    for (std::size_t k = 0; k < osd.boxes.size(); ++k) {
      object_pixels += expectSameLabels(whole, frames, osd.frame, osd.boxes[k], {},
                                        osd.name + " object " + std::to_string(k + 1));
      EXPECT_FALSE(frames.getResult().whole_frame) << osd.name;
      ++objects;
    }
  }
  std::cout << "OSD shard " << GetParam() << ": " << objects << " objects of "
            << frames_with_objects << " frames, labels equal to the whole-frame path ("
            << object_pixels << " object pixels)\n";
  EXPECT_GT(objects, 90 / kOsdShards);  // 117 objects in all
  EXPECT_GT(object_pixels, 30000);
}

INSTANTIATE_TEST_SUITE_P(Shards, OrganizedFrameOsd, ::testing::Range(0, kOsdShards));

TEST(OrganizedFrame, EqualsTheEvalsWholeGraphPathWithItsMaskAndDepthBoxes) {
  // The eval's scenes mask out unlabelled pixels and cut the whole graph: a sample of the
  // frames, every object, its box and its box limited in depth.
  const std::vector<std::string> files = osdFiles();
  if (files.empty())
    GTEST_SKIP() << GRABCUT3D_SHARED_DATASETS
                 << "/osd is absent: the OSD Kinect frames are not available here";
  OrganizedFrameSegmenter frames;
  int objects = 0;
  for (std::size_t f = 0; f < files.size(); f += 12) {
    const OsdFrame osd = loadOsdFrame(files[f]);
    WholeGraphPath whole(osd.frame, osd.valid);
    for (std::size_t k = 0; k < osd.boxes.size(); ++k, ++objects) {
      expectSameLabels(whole, frames, osd.frame, osd.boxes[k], osd.valid,
                       osd.name + " (masked) object " + std::to_string(k + 1));
      expectSameLabels(whole, frames, osd.frame, osd.depth[k], osd.valid,
                       osd.name + " (masked, depth) object " + std::to_string(k + 1));
    }
  }
  EXPECT_GE(objects, 8);
}

/// A generated scene seen by object 1's box camera, as a Kinect records it.
Frame generatedFrame(PixelRect& rect) {
  SyntheticSceneSpec spec;
  spec.target_faces = 40000;
  spec.num_objects = 3;
  spec.seed = 2;
  const SyntheticScene scene = generateSyntheticScene(spec);
  const SyntheticFrame frame = renderSyntheticFrame(scene, scene.objects[0].loose_box.camera);
  rect = scene.objects[0].loose_box.rect;
  return syntheticFrameCloud(frame);
}

TEST(OrganizedFrame, EqualsTheWholeFramePathOnAGeneratedFrameWithAndWithoutColour) {
  PixelRect rect;
  const Frame frame = generatedFrame(rect);
  const BoxPrompt box = pixelBox(kinectCamera(), rect);
  WholeFramePath whole(frame);
  OrganizedFrameSegmenter frames;
  EXPECT_GT(expectSameLabels(whole, frames, frame, box, {}, "generated"), 2000);
  const OrganizedFrameResult& result = frames.getResult();
  EXPECT_FALSE(result.whole_frame);
  // Only the rectangle and its margin were meshed.
  EXPECT_LE(result.window.width(), int(rect.u_max - rect.u_min) + 8);
  EXPECT_LE(result.window.height(), int(rect.v_max - rect.v_min) + 8);
  EXPECT_LT(result.window_faces, 2 * std::int64_t(result.window.width()) * result.window.height());
  EXPECT_GE(result.region_faces, result.segmentation.initial_foreground);
  for (const char* stage : {"mesh", "region", "graph", "cut", "mask"}) {
    const auto at = std::find_if(result.timings.begin(), result.timings.end(),
                                 [&](const auto& entry) { return entry.first == stage; });
    EXPECT_NE(at, result.timings.end()) << stage;
  }
  // The colour term reads the same face colours in both paths.
  Parameters colour;
  colour.colour.weight = 1.0;
  whole.setParameters(colour);
  frames.setParameters(colour);
  expectSameLabels(whole, frames, frame, box, {}, "generated, colour");
  EXPECT_TRUE(frames.getResult().segmentation.colour_active);
  // The depth reach limits F the same way in both (the organized path gives F, the mesh path
  // the box): the wall behind the object leaves F.
  const std::int64_t whole_frustum = frames.getResult().segmentation.initial_foreground;
  Parameters reach;
  reach.frustum.depth_reach = 0.25;
  whole.setParameters(reach);
  frames.setParameters(reach);
  expectSameLabels(whole, frames, frame, box, {}, "generated, depth reach");
  EXPECT_LT(frames.getResult().segmentation.initial_foreground, whole_frustum);
}

TEST(OrganizedFrame, AFiniteBackgroundCostCutsTheWholeFrameAsTheMeshPathDoes) {
  PixelRect rect;
  const Frame frame = generatedFrame(rect);
  const BoxPrompt box = pixelBox(kinectCamera(), rect);
  Parameters finite;
  finite.energy.hard_background_cost = 2.0;  // faces outside the box may join the object
  WholeFramePath whole(frame);
  whole.setParameters(finite);
  OrganizedFrameSegmenter frames;
  frames.setParameters(finite);
  expectSameLabels(whole, frames, frame, box, {}, "finite K");
  EXPECT_TRUE(frames.getResult().whole_frame);
  EXPECT_EQ(frames.getResult().region_faces, frames.getResult().window_faces);
}

TEST(OrganizedFrame, AFrameNotInTheCamerasCoordinatesIsMeshedWhole) {
  PixelRect rect;
  const Frame frame = generatedFrame(rect);
  // The same rectangle seen by a longer lens: the frame's points are off their pixels' rays.
  PinholeCamera other = kinectCamera();
  other.fx = other.fy = 600.0;
  const BoxPrompt box = pixelBox(other, rect);
  WholeFramePath whole(frame);
  OrganizedFrameSegmenter frames;
  expectSameLabels(whole, frames, frame, box, {}, "another camera");
  EXPECT_TRUE(frames.getResult().whole_frame);
  EXPECT_EQ(frames.getResult().window.width(), 640);
}

TEST(OrganizedFrame, EqualsTheWholeFramePathOnPclsGrabberFrames) {
  // PCL's grabber sequence has its principal point half a pixel off the Kinect default that
  // PCD frames are given: within the window check's tolerance, so only the box is meshed.
  const std::string folder = std::string(GRABCUT3D_SHARED_DATASETS) + "/pcl/grabber_sequences";
  if (!std::filesystem::is_directory(folder))
    GTEST_SKIP() << folder << " is absent: PCL's grabber sequence is not available here";
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".pcd") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  Frame frame;
  ASSERT_EQ(pcl::io::loadPCDFile(files.front(), frame), 0);
  const BoxPrompt box = pixelBox(kinectCamera(), {360, 170, 515, 325});  // the README's box
  WholeFramePath whole(frame);
  OrganizedFrameSegmenter frames;
  EXPECT_GT(expectSameLabels(whole, frames, frame, box, {}, files.front()), 5000);
  EXPECT_FALSE(frames.getResult().whole_frame);
}

TEST(OrganizedFrame, ReusedBuffersGiveTheResultsOfAFreshSegmenter) {
  PixelRect rect;
  const Frame frame = generatedFrame(rect);
  const PixelRect small{rect.u_min + 10, rect.v_min + 10, rect.u_min + 40, rect.v_min + 40};
  OrganizedFrameSegmenter reused;
  const std::vector<std::uint8_t> first = reused.segment(frame, rect, kinectCamera()).mask;
  reused.segment(frame, small, kinectCamera());
  const OrganizedFrameResult again = reused.segment(frame, rect, kinectCamera());
  EXPECT_EQ(again.mask, first);
  const OrganizedFrameResult fresh = segmentOrganizedFrame(frame, rect, kinectCamera());
  EXPECT_EQ(fresh.mask, first);
  EXPECT_EQ(fresh.object_triangles, again.object_triangles);
  EXPECT_EQ(fresh.segmentation.energy, again.segmentation.energy);
  EXPECT_EQ(segmentOrganizedFrame(frame, small, kinectCamera()).mask,
            reused.segment(frame, small, kinectCamera()).mask);
}

std::string errorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

// Object seeds (an ObjectFollower's evidence): pixels the box's cut leaves background become
// object when seeded; no seed at all is the cut without seeds; a mask of the wrong size is an
// error.
TEST(OrganizedFrame, ObjectSeedsAreObjectAndNoSeedsChangeNothing) {
  PixelRect rect;
  const Frame frame = generatedFrame(rect);
  const BoxPrompt box = pixelBox(kinectCamera(), rect);
  const auto view = OrganizedFrameSegmenter::viewOf(frame);
  OrganizedFrameSegmenter segmenter;
  const std::vector<std::uint8_t> plain = segmenter.segment(view, box, {}).mask;
  EXPECT_EQ(segmenter.getResult().object_seeds, 0);
  const std::vector<std::uint8_t> none(frame.size(), 0);
  EXPECT_EQ(segmenter.segment(view, box, {}, none).mask, plain);
  // Seeds on a 4-pixel grid over background pixels of the box's lower quarter (the floor).
  std::vector<std::uint8_t> seeds(frame.size(), 0);
  std::vector<std::size_t> seeded;
  const int W = int(frame.width);
  for (int v = int(rect.v_max) - int((rect.v_max - rect.v_min) / 4); v < int(rect.v_max); v += 4) {
    for (int u = int(rect.u_min) + 4; u < int(rect.u_max) - 4 && seeded.size() < 40; u += 4) {
      const std::size_t i = std::size_t(v) * W + u;
      if (plain[i] || !std::isfinite(frame[i].z)) continue;
      seeds[i] = 1;
      seeded.push_back(i);
    }
  }
  ASSERT_GE(seeded.size(), 10u);
  const OrganizedFrameResult& result = segmenter.segment(view, box, {}, seeds);
  // A seed pixel that no region face uses (its faces shadowed) seeds nothing.
  EXPECT_LE(result.object_seeds, std::int64_t(seeded.size()));
  EXPECT_GE(10 * result.object_seeds, 9 * std::int64_t(seeded.size()));
  std::size_t object = 0;
  for (std::size_t i : seeded) object += result.mask[i];
  EXPECT_GE(2 * object, seeded.size());  // a seeded face and its disc make most pixels object
  EXPECT_NE(errorOf([&] {
              segmenter.segment(view, box, {}, {1, 0});
            }).find("the seed mask has 2 entries"),
            std::string::npos);
}

TEST(OrganizedFrame, BadRectanglesAndFramesAreNamedErrors) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Frame frame(640, 480);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      auto& p = frame.at(u, v);
      const float z = u < 320 ? 1.0f : nan;  // the right half has no depth
      p.x = float((u - 319.5) / 525.0) * z;
      p.y = float((v - 239.5) / 525.0) * z;
      p.z = z;
    }
  }
  const PinholeCamera camera = kinectCamera();
  const std::string outside = errorOf([&] {
    segmentOrganizedFrame(frame, {700, 10, 800, 90}, camera);
  });
  EXPECT_NE(outside.find("the rectangle [700, 10, 800, 90]"), std::string::npos) << outside;
  const std::string empty = errorOf([&] {
    segmentOrganizedFrame(frame, {400, 10, 500, 90}, camera);
  });
  EXPECT_NE(empty.find("the rectangle [400, 10, 500, 90] holds no valid pixel"), std::string::npos)
      << empty;
  // Masked out is not valid either.
  std::vector<std::uint8_t> valid(frame.size(), 0);
  const std::string masked = errorOf([&] {
    segmentOrganizedFrame(frame, {10, 10, 90, 90}, camera, {}, valid);
  });
  EXPECT_NE(masked.find("holds no valid pixel"), std::string::npos) << masked;
  EXPECT_NE(errorOf([&] {
              segmentOrganizedFrame(frame, {10, 10, 90, 90}, camera, {}, {1, 0});
            }).find("the validity mask has 2 entries"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              segmentOrganizedFrame(frame, {10, 10, 90, 90}, kinectCamera(320, 240));
            }).find("the camera is 320 x 240 but the frame 640 x 480"),
            std::string::npos);
  pcl::PointCloud<pcl::PointXYZ> line;
  for (int i = 0; i < 10; ++i) line.push_back({float(i), 0.0f, 1.0f});
  EXPECT_NE(errorOf([&] {
              segmentOrganizedFrame(line, {1, 0, 5, 0}, camera);
            }).find("not organized"),
            std::string::npos);
  // A flat wall in a good box: segmented, and deterministic.
  const OrganizedFrameResult wall = segmentOrganizedFrame(frame, {100, 100, 200, 200}, camera);
  EXPECT_GT(wall.segmentation.initial_foreground, 0);
  EXPECT_EQ(segmentOrganizedFrame(frame, {100, 100, 200, 200}, camera).mask, wall.mask);
}

}  // namespace
}  // namespace grabcut3d
