// Clicks on meshes: the ray picks the nearest face; in the PCL-style class a clicked face always
// gets its label (box region or whole graph), the box region grows for clicks outside the
// frusta, the graph is reused, simulated clicks fix errors, and bad clicks are named.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <random>

#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/evaluation/click_simulation.h"
#include "grabcut3d/evaluation/prompt_protocol.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/mesh/mesh_view.h"
#include "grabcut3d/mesh/picking.h"
#include "grabcut3d/synthetic/synthetic_scene.h"
#include "test_cameras.h"
#include "test_meshes.h"
namespace grabcut3d {
namespace {

using namespace testing;

// The click a user would make at the centre of `mask` (largestErrorCentre of nothing found),
// from `camera`; none when that face is hidden.
std::optional<Click> clickAtCentre(const MeshView& view, const SurfaceGraph& graph,
                                   const PinholeCamera& camera,
                                   const std::vector<std::uint8_t>& mask, bool object) {
  const SimulatedClick centre =
      largestErrorCentre(graph, std::vector<std::uint8_t>(mask.size(), 0), mask);
  if (centre.node < 0) return std::nullopt;
  return clickOnNode(view, graph, camera, centre.node, object);
}

TEST(ClickPrompt, PickFaceTakesTheNearestHitNotTheFirstFace) {
  const MeshArrays mesh = stackedGrids();
  const MeshView view = viewOfMeshArrays(mesh);
  const PinholeCamera camera = topCamera(5, 5, 4);
  const std::vector<Eigen::Vector3d> centroids = faceCentroids(mesh);
  const std::int64_t lower_faces = mesh.numFaces() / 2;
  for (std::int64_t f = 0; f < lower_faces; f += 7) {
    // The ray through a lower face's centroid meets the upper copy first.
    const Click on_lower = clickAt(camera, centroids[f], true);
    EXPECT_GE(pickFace(view, on_lower), lower_faces) << "face " << f;
    const Click on_upper = clickAt(camera, centroids[f + lower_faces], true);
    EXPECT_EQ(pickFace(view, on_upper), f + lower_faces) << "face " << f;
  }
  // Seen from below, the lower grid is the nearer one.
  PinholeCamera below;
  below.world_to_camera << 1, 0, 0, -5, 0, 1, 0, -5, 0, 0, 1, 3, 0, 0, 0, 1;
  EXPECT_EQ(pickFace(view, clickAt(below, centroids[13], false)), 13);
  // Beside the grids: no face.
  EXPECT_EQ(pickFace(view, clickAt(camera, Eigen::Vector3d(20, 20, 0), true)), -1);
}

TEST(ClickPrompt, ClicksInTheMeshClassHoldOnTheBoxRegionAndTheWholeGraph) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 4});
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  const MeshView view = viewOfMeshArrays(scene.mesh);
  const SurfaceGraph graph = buildFaceGraph(scene.mesh);
  const SyntheticObject& target = scene.objects[0];
  const BoxPrompt box = jitterBox(target.tight_box, 0.1, 0.0, 0.8);  // cuts the object
  const PinholeCamera& camera = box.camera;
  const std::int32_t n = graph.numNodes();
  std::vector<std::uint8_t> in_box(n), out_box(n), floor_in_box(n), other(n);
  for (std::int32_t f = 0; f < n; ++f) {
    const bool inside = box.contains(graph.positions[f]);
    in_box[f] = inside && scene.face_labels[f] == target.label;
    out_box[f] = !inside && scene.face_labels[f] == target.label;
    floor_in_box[f] = inside && scene.face_labels[f] == 0;
    other[f] = scene.face_labels[f] == scene.objects[1].label;
  }
  // An object click inside the box (first: its disc lies within F), one on the part of the
  // object the box cut off, background clicks on the floor in the box and on another object.
  std::vector<Click> clicks;
  std::size_t outside_click = 0;  // the count of clicks once the one outside the box is added
  const std::vector<std::uint8_t>* masks[] = {&in_box, &out_box, &floor_in_box, &other};
  for (int m = 0; m < 4; ++m) {
    const std::optional<Click> click = clickAtCentre(view, graph, camera, *masks[m], m < 2);
    if (click) clicks.push_back(*click);
    if (click && m == 1) outside_click = clicks.size();
  }
  ASSERT_GT(outside_click, 0u) << "the part of the object outside the box is hidden";
  ASSERT_GE(clicks.size(), 3u);

  GrabCut3DMesh region, whole;
  region.setInputMesh(mesh);
  whole.setInputMesh(mesh);
  whole.setRestrictToBoxRegion(false);
  pcl::PointIndices region_faces, whole_faces;
  for (GrabCut3DMesh* grabcut : {&region, &whole}) {
    grabcut->setBoxes({box});
    grabcut->segment(region_faces);
  }
  for (std::size_t count = 1; count <= clicks.size(); ++count) {
    const std::vector<Click> some(clicks.begin(), clicks.begin() + count);
    region.setClicks(some);
    whole.setClicks(some);
    region.segment(region_faces);
    whole.segment(whole_faces);
    EXPECT_EQ(region_faces.indices, whole_faces.indices) << count << " clicks";
    EXPECT_DOUBLE_EQ(region.getResult().energy, whole.getResult().energy);
    EXPECT_TRUE(whole.getGraphReused());
    if (count == 1) EXPECT_TRUE(region.getGraphReused());  // the disc is inside F
    // The click outside the box: the region grows for it, its graph is rebuilt.
    if (count == outside_click) EXPECT_FALSE(region.getGraphReused());
    ASSERT_EQ(region.getClickedFaces().size(), count);
    for (std::size_t c = 0; c < count; ++c) {
      const std::int64_t face = region.getClickedFaces()[c];
      EXPECT_EQ(region.getResult().labels[face], some[c].object ? 1 : 0) << "click " << c;
      EXPECT_EQ(whole.getResult().labels[face], some[c].object ? 1 : 0) << "click " << c;
    }
  }
  // The same clicks again: nothing new to add to the region, its graph is reused.
  region.segment(region_faces);
  EXPECT_TRUE(region.getGraphReused());
  EXPECT_EQ(region_faces.indices, whole_faces.indices);
  // New boxes: a new region.
  region.setBoxes({target.loose_box});
  region.segment(region_faces);
  EXPECT_FALSE(region.getGraphReused());
}

// The protocol's user (clicks at the centre of the largest error, from the box's camera) on
// boxes scaled about the tight box's centre: too large (2.5) the box holds a neighbour that the
// cut takes instead of object 2, and one object click brings the target back; too small (0.9)
// the box cuts through the object and the cut drops it all (docs/evaluation.md), unless the
// box's guard falls back to a candidate and says so, and clicks win back only the faces near
// them (outside the box stays hard background). The IoU never falls with a click, and each
// clicked face has its label.
TEST(ClickPrompt, ClicksAtTheLargestErrorFixTheNeighbourAndNeverHurt) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 4});
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  const MeshView view = viewOfMeshArrays(scene.mesh);
  const SurfaceGraph graph = buildFaceGraph(scene.mesh);
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  for (double scale : {0.9, 2.5}) {
    for (const SyntheticObject& object : scene.objects) {
      std::vector<std::uint8_t> truth(scene.face_labels.size());
      for (std::size_t f = 0; f < truth.size(); ++f)
        truth[f] = scene.face_labels[f] == object.label;
      const BoxPrompt box = jitterBox(object.tight_box, 0.0, 0.0, scale);
      grabcut.setBoxes({box});
      std::vector<Click> clicks;
      grabcut.setClicks(clicks);
      pcl::PointIndices faces;
      grabcut.segment(faces);
      std::vector<double> iou = {scoreBinary(grabcut.getResult().labels, truth).iou()};
      const std::string box_fallback = grabcut.getResult().fallback;
      for (int k = 0; k < 3; ++k) {
        const SimulatedClick next = largestErrorCentre(graph, grabcut.getResult().labels, truth);
        if (next.node < 0) break;
        const auto click = clickOnNode(view, graph, box.camera, next.node, next.object);
        if (!click) break;  // hidden from the box's camera
        clicks.push_back(*click);
        grabcut.setClicks(clicks);
        grabcut.segment(faces);
        EXPECT_EQ(grabcut.getResult().labels[next.node], next.object ? 1 : 0);
        iou.push_back(scoreBinary(grabcut.getResult().labels, truth).iou());
        EXPECT_GE(iou.back(), iou[iou.size() - 2] - 1e-9)
            << "scale " << scale << ", object " << object.label << ", click " << k;
      }
      if (scale == 2.5 && object.label == 2) {
        EXPECT_LT(iou.front(), 0.5);
        EXPECT_GE(iou.back(), 0.95);
      }
      if (scale == 0.9)
        EXPECT_TRUE(iou.front() < 0.1 || box_fallback.rfind("empty: ", 0) == 0)
            << "object " << object.label << ": IoU " << iou.front() << ", fallback '"
            << box_fallback << "'";
    }
  }
}

TEST(ClickPrompt, ErrorsNameTheClick) {
  const SyntheticScene scene = generateSyntheticScene(SyntheticSceneSpec{20000, 3, 0.0, true, 4});
  auto mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
  GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  const BoxPrompt& box = scene.objects[0].loose_box;
  grabcut.setBoxes({box});
  Click up;  // a camera far below the floor, looking further down: nothing there
  up.camera = topCamera(0, 0, -100);
  up.pixel = {320, 240};
  Click good = up;
  good.camera = box.camera;
  good.pixel = {(box.rect.u_min + box.rect.u_max) / 2, (box.rect.v_min + box.rect.v_max) / 2};
  grabcut.setClicks({good, up});
  pcl::PointIndices faces;
  try {
    grabcut.segment(faces);
    FAIL() << "a click that hits no face";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("click 1: the ray through pixel"), std::string::npos)
        << error.what();
  }
  Click outside = good;
  outside.pixel = {-1, 10};
  grabcut.setClicks({good, good, outside});
  try {
    grabcut.segment(faces);
    FAIL() << "a pixel outside the image";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("click 2: pixel"), std::string::npos) << error.what();
  }
  // After the failures, a good click is picked afresh (nothing stale from the failed runs).
  grabcut.setClicks({good});
  grabcut.segment(faces);
  ASSERT_EQ(grabcut.getClickedFaces().size(), 1u);
  EXPECT_EQ(grabcut.getClickedFaces()[0], pickFace(viewOfMeshArrays(scene.mesh), good));
  EXPECT_EQ(grabcut.getResult().labels[grabcut.getClickedFaces()[0]], 1);
  GrabCut3DMesh from_graph;
  from_graph.setInputGraph(std::make_shared<SurfaceGraph>(buildFaceGraph(scene.mesh)));
  from_graph.setBoxes({box});
  from_graph.setClicks({good});
  EXPECT_THROW(from_graph.segment(faces), Error);
}
}  // namespace
}  // namespace grabcut3d
