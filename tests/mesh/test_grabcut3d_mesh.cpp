// The PCL-style class end to end: inputs, errors, graph reuse, and the extraction of every
// object of generated scenes from its loose box.

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "cancelling_listener.h"
#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/mesh/mesh_view.h"
#include "grabcut3d/synthetic/synthetic_scene.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

std::vector<std::uint8_t> objectMask(const SyntheticScene& scene, int label) {
  std::vector<std::uint8_t> mask(scene.face_labels.size());
  for (std::size_t f = 0; f < mask.size(); ++f) mask[f] = scene.face_labels[f] == label;
  return mask;
}

TEST(GrabCut3DMesh, MissingInputsAreClearErrors) {
  GrabCut3DMesh grabcut;
  pcl::PointIndices faces;
  EXPECT_THROW(grabcut.segment(faces), Error);  // no boxes, no mesh
  grabcut.setBoxes({BoxPrompt{}});
  try {
    grabcut.segment(faces);
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("setInputMesh"), std::string::npos);
  }
  grabcut.setInputMesh(std::make_shared<pcl::PolygonMesh>());
  EXPECT_THROW(grabcut.segment(faces), Error);  // no faces
}

class SyntheticScenes : public ::testing::TestWithParam<SyntheticSceneSpec> {};

TEST_P(SyntheticScenes, EveryObjectFromItsLooseBoxReachesIou95) {
  const SyntheticScene scene = generateSyntheticScene(GetParam());
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  for (const SyntheticObject& object : scene.objects) {
    grabcut.setBoxes({object.loose_box});
    pcl::PointIndices faces;
    grabcut.segment(faces);
    const SegmentationResult& result = grabcut.getResult();
    const BinaryScores scores = scoreBinary(result.labels, objectMask(scene, object.label));
    EXPECT_GE(scores.iou(), 0.95) << "object " << object.label << " (" << object.shape
                                  << "), iterations " << result.iterations;
    EXPECT_EQ(faces.indices.size(), static_cast<std::size_t>(result.object_nodes));
    // The box held more than the object: the cut did the work.
    EXPECT_GT(result.initial_foreground, scores.true_positive + scores.false_negative);
  }
}

// A depth reach drops the far surface from F, but the mesh still has it: the occlusion join must
// not take the far surface's absence for surface hidden behind an occluder. (When it did, the
// cylinder of seed 2 seen along its length was joined to a piece of the cup beside it: 0.82.)
TEST(GrabCut3DMesh, ADepthReachKeepsEveryObjectOfTheGeneratedScene) {
  SyntheticSceneSpec spec;
  spec.target_faces = 150000;
  spec.seed = 2;
  spec.back_wall = true;
  spec.noise = 0.1;
  const SyntheticScene scene = generateSyntheticScene(spec);
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh)));
  Parameters whole, reach;  // the whole frustum (the default), and a reach
  whole.frustum.depth_reach = 0.0;
  reach.frustum.depth_reach = 2.0;
  int reached = 0;  // objects whose F the reach cut
  for (const SyntheticObject& object : scene.objects) {
    grabcut.setBoxes({object.loose_box});
    pcl::PointIndices faces;
    grabcut.setParameters(whole);
    grabcut.segment(faces);
    const std::int64_t whole_frustum = grabcut.getResult().initial_foreground;
    grabcut.setParameters(reach);
    grabcut.segment(faces);
    const SegmentationResult& result = grabcut.getResult();
    const BinaryScores scores = scoreBinary(result.labels, objectMask(scene, object.label));
    EXPECT_GE(scores.iou(), 0.95) << "object " << object.label << " (" << object.shape << ")";
    reached += result.initial_foreground < whole_frustum;
  }
  EXPECT_GT(reached, 0) << "the reach dropped nothing from any box";
}

// The test scenes: two sizes, two layouts (seed 2 with the back wall, seed 4 without), without
// and with vertex noise. The parameters were chosen on other seeds (1, 3, 5: docs/parameters.md).
std::vector<SyntheticSceneSpec> testScenes() {
  std::vector<SyntheticSceneSpec> specs;
  for (std::int64_t faces : {60000, 150000}) {
    for (std::uint32_t seed : {2u, 4u}) {
      for (double noise : {0.0, 0.1}) {
        SyntheticSceneSpec spec;
        spec.target_faces = faces;
        spec.seed = seed;
        spec.back_wall = seed == 2;
        spec.noise = noise;
        specs.push_back(spec);
      }
    }
  }
  return specs;
}

INSTANTIATE_TEST_SUITE_P(Generated, SyntheticScenes, ::testing::ValuesIn(testScenes()),
                         [](const ::testing::TestParamInfo<SyntheticSceneSpec>& info) {
                           const SyntheticSceneSpec& spec = info.param;
                           return std::to_string(spec.target_faces) + "faces_seed" +
                                  std::to_string(spec.seed) + "_noise" +
                                  std::to_string(int(spec.noise * 10));
                         });

TEST(GrabCut3DMesh, InputIsReadOnceAndBothOutputsAgree) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 4});
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  grabcut.setBoxes({scene.objects[0].loose_box});
  pcl::PointIndices faces;
  grabcut.segment(faces);
  auto has_stage = [&](const std::string& stage) {
    for (const auto& [name, seconds] : grabcut.getResult().timings)
      if (name == stage) return true;
    return false;
  };
  EXPECT_TRUE(has_stage("ingestion"));
  EXPECT_TRUE(has_stage("region"));
  pcl::PolygonMesh object;
  grabcut.segment(object);
  EXPECT_FALSE(has_stage("ingestion"));
  EXPECT_EQ(object.polygons.size(), faces.indices.size());
  // The object mesh keeps only the vertices its faces use.
  EXPECT_LT(object.cloud.width, mesh->cloud.width);

  // The same through VTK polydata.
  GrabCut3DMesh from_vtk;
  from_vtk.setInputPolyData(polyDataFromPolygonMesh(*mesh));
  from_vtk.setBoxes({scene.objects[0].loose_box});
  pcl::PointIndices vtk_faces;
  from_vtk.segment(vtk_faces);
  EXPECT_EQ(vtk_faces.indices, faces.indices);

  // The same through a view of flat arrays (the Python binding's numpy arrays), read in place.
  GrabCut3DMesh from_view;
  from_view.setInputView(viewOfMeshArrays(scene.mesh));
  from_view.setBoxes({scene.objects[0].loose_box});
  pcl::PointIndices view_faces;
  from_view.segment(view_faces);
  EXPECT_EQ(view_faces.indices, faces.indices);
  EXPECT_THROW(from_view.segment(object), Error);  // the object mesh needs a PCL input
}

// A segment() cancelled as any of its stages starts (the box's region and adjacency included)
// throws Cancelled, and the same object's next segment(), with a fresh token, gives the labels of
// an object that was never cancelled. Each round first segments another box to the end, so the
// cancelled call has a graph to replace, as in the viewer when a new box replaces the one cut.
TEST(GrabCut3DMesh, ACancelledSegmentationLeavesTheObjectUsable) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 4});
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  const std::vector<BoxPrompt> first = {scene.objects[0].loose_box},
                               second = {scene.objects[1].loose_box};
  GrabCut3DMesh never_cancelled;
  never_cancelled.setInputMesh(mesh);
  never_cancelled.setBoxes(second);
  std::vector<std::string> stages;
  never_cancelled.setStageListener([&](const std::string& stage) { stages.push_back(stage); });
  pcl::PointIndices expected;
  never_cancelled.segment(expected);
  const std::vector<std::string> all_stages = stages;
  ASSERT_GE(all_stages.size(), 4u);
  EXPECT_EQ(all_stages[0], "region");

  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  for (std::size_t at = 0; at < all_stages.size(); ++at) {
    SCOPED_TRACE(::testing::Message() << "cancelled at " << all_stages[at]);
    pcl::PointIndices faces;
    grabcut.setStageListener(nullptr);
    grabcut.setCancelToken(CancelToken());
    grabcut.setBoxes(first);
    grabcut.segment(faces);
    const SegmentationResult first_result = grabcut.getResult();

    const CancelToken token;
    grabcut.setCancelToken(token);
    grabcut.setStageListener(testing::cancellingAtStage(stages, token, at));
    grabcut.setBoxes(second);
    EXPECT_THROW(grabcut.segment(faces), Cancelled);
    EXPECT_EQ(stages.size(), at + 1);
    EXPECT_EQ(grabcut.getResult().labels, first_result.labels);  // the last finished result

    grabcut.setStageListener(nullptr);
    grabcut.setCancelToken(CancelToken());
    grabcut.segment(faces);
    EXPECT_EQ(faces.indices, expected.indices);
  }
}

// The library keeps no shared mutable state: segmentations on eight threads at once, each of
// its own scene, give the labels they give one after another.
TEST(GrabCut3DMesh, ConcurrentSegmentationsGiveTheSequentialLabels) {
  constexpr int kThreads = 8;
  std::vector<SyntheticScene> scenes;
  for (int k = 0; k < kThreads; ++k)
    scenes.push_back(generateSyntheticScene(
        SyntheticSceneSpec{8000, 2, 0.05, k % 2 == 0, std::uint32_t(10 + k)}));
  auto labelsOf = [&](int k) {
    GrabCut3DMesh grabcut;
    grabcut.setInputView(viewOfMeshArrays(scenes[k].mesh));
    grabcut.setBoxes({scenes[k].objects[0].loose_box});
    pcl::PointIndices faces;
    grabcut.segment(faces);
    return grabcut.getResult().labels;
  };
  std::vector<std::vector<std::uint8_t>> sequential, concurrent(kThreads);
  for (int k = 0; k < kThreads; ++k) sequential.push_back(labelsOf(k));
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) threads.emplace_back([&, k] { concurrent[k] = labelsOf(k); });
  for (std::thread& thread : threads) thread.join();
  for (int k = 0; k < kThreads; ++k) {
    EXPECT_GT(std::count(sequential[k].begin(), sequential[k].end(), 1), 0) << "scene " << k;
    EXPECT_EQ(concurrent[k], sequential[k]) << "scene " << k;
  }
}

TEST_P(SyntheticScenes, BoxRegionGivesTheLabelsOfTheWholeGraph) {
  const SyntheticScene scene = generateSyntheticScene(GetParam());
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  GrabCut3DMesh region, whole;
  region.setInputMesh(mesh);
  whole.setInputMesh(mesh);
  whole.setRestrictToBoxRegion(false);
  for (const SyntheticObject& object : scene.objects) {
    for (const BoxPrompt& box : {object.loose_box, object.tight_box}) {
      region.setBoxes({box});
      whole.setBoxes({box});
      pcl::PointIndices region_faces, whole_faces;
      region.segment(region_faces);
      whole.segment(whole_faces);
      EXPECT_EQ(region_faces.indices, whole_faces.indices) << "object " << object.label;
      EXPECT_EQ(region.getResult().iterations, whole.getResult().iterations);
      EXPECT_DOUBLE_EQ(region.getResult().energy, whole.getResult().energy);
      EXPECT_DOUBLE_EQ(region.getResult().weights.mean_angular,
                       whole.getResult().weights.mean_angular);
    }
  }
  // The whole graph was built once, for all the boxes.
  EXPECT_EQ(whole.getGraph()->numNodes(), scene.mesh.numFaces());
}

TEST(GrabCut3DMesh, TwoViewsIntersect) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 5});
  const SyntheticObject& target = scene.objects[1];
  // A second, much wider box from another object's camera: the intersection still holds the
  // target, so the result must not get worse than with the target's box alone.
  BoxPrompt wide = scene.objects[0].loose_box;
  wide.rect = {0, 0, double(wide.camera.width), double(wide.camera.height)};
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  pcl::PointIndices faces;
  grabcut.setBoxes({target.loose_box});
  grabcut.segment(faces);
  const std::int64_t one_box_region = grabcut.getResult().initial_foreground;
  const double one_box =
      scoreBinary(grabcut.getResult().labels, objectMask(scene, target.label)).iou();
  grabcut.setBoxes({target.loose_box, wide});
  grabcut.segment(faces);
  EXPECT_LE(grabcut.getResult().initial_foreground, one_box_region);
  EXPECT_GE(scoreBinary(grabcut.getResult().labels, objectMask(scene, target.label)).iou(),
            one_box - 1e-9);
  // Boxes around two different objects: the intersection holds neither.
  grabcut.setBoxes({scene.objects[0].tight_box, scene.objects[2].tight_box});
  grabcut.segment(faces);
  EXPECT_LT(grabcut.getResult().object_nodes,
            0.5 * std::count(scene.face_labels.begin(), scene.face_labels.end(), 1));
}

}  // namespace
}  // namespace grabcut3d
