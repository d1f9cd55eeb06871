// Corrective clicks: the ray picks the nearest face, the disc grows over the links, a clicked
// face always gets its label (solver and PCL-style class, box region or whole graph), the box
// region grows for clicks outside the frusta, the graph is reused, and the prompt file's
// clicks parse, round-trip and fail with messages naming the element.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <random>

#include "grabcut3d/binary_scores.h"
#include "grabcut3d/click_prompt.h"
#include "grabcut3d/click_simulation.h"
#include "grabcut3d/component_filter.h"
#include "grabcut3d/error.h"
#include "grabcut3d/grabcut3d_mesh.h"
#include "grabcut3d/mesh_conversion.h"
#include "grabcut3d/mesh_view.h"
#include "grabcut3d/prompt_io.h"
#include "grabcut3d/prompt_protocol.h"
#include "grabcut3d/segmentation.h"
#include "grabcut3d/synthetic_scene.h"
#include "random_graphs.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// A camera at (cx, cy, height) looking straight down (-z): world x right, world y up the image.
PinholeCamera topCamera(double x, double y, double height) {
  PinholeCamera camera;
  camera.world_to_camera << 1, 0, 0, -x, 0, -1, 0, y, 0, 0, -1, height, 0, 0, 0, 1;
  return camera;
}

Click clickAt(const PinholeCamera& camera, const Eigen::Vector3d& world, bool object) {
  Click click;
  click.camera = camera;
  click.pixel = camera.project(camera.toCamera(world));
  click.object = object;
  return click;
}

// Two copies of a 10 x 10 grid: the first at z = 0, the second at z = 1 (nearer a camera above).
MeshArrays stackedGrids() {
  return testing::withMovedCopy(testing::grid(10, 10), Eigen::Vector3f(0, 0, 1));
}

TEST(ClickPrompt, PixelRayPassesThroughTheProjectedPoint) {
  const PinholeCamera camera = topCamera(5, 5, 4);
  const Eigen::Vector3d point(2.5, 7.25, 0.5);
  const Eigen::Vector2d pixel = camera.project(camera.toCamera(point));
  const Eigen::Vector3d direction = camera.pixelDirection(pixel);
  EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
  const Eigen::Vector3d to_point = (point - camera.centre()).normalized();
  EXPECT_NEAR((direction - to_point).norm(), 0.0, 1e-12);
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

TEST(ClickPrompt, GeodesicDiscGrowsOverTheLinks) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(10, 10));
  const std::int32_t centre = 2 * (5 * 10 + 5);  // a face in the middle
  EXPECT_EQ(geodesicDisc(graph, centre, 0.0), std::vector<std::int32_t>{centre});
  const std::vector<std::int32_t> small = geodesicDisc(graph, centre, 0.5);
  const std::vector<std::int32_t> large = geodesicDisc(graph, centre, 2.0);
  // Each disc holds the centre's neighbours within the radius, lies within the radius (a link
  // is never shorter than the straight line) and grows with it.
  for (std::int64_t k = graph.offsets[centre]; k < graph.offsets[centre + 1]; ++k) {
    const bool within = graph.geodesic[k] <= 0.5;
    EXPECT_EQ(std::binary_search(small.begin(), small.end(), graph.neighbors[k]), within);
  }
  for (std::int32_t i : large)
    EXPECT_LE((graph.positions[i] - graph.positions[centre]).norm(), 2.0 + 1e-12);
  EXPECT_GT(large.size(), small.size());
  for (std::int32_t i : small) EXPECT_TRUE(std::binary_search(large.begin(), large.end(), i));
  // Links not flagged crossable (creases) stop it: with the links leaving x >= 6 blocked, the
  // disc keeps to x < 6.
  std::vector<std::uint8_t> crossable(graph.neighbors.size(), 1);
  for (std::int32_t i = 0; i < graph.numNodes(); ++i)
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      if ((graph.positions[i].x() < 6) != (graph.positions[graph.neighbors[k]].x() < 6))
        crossable[k] = 0;
  const std::vector<std::int32_t> stopped = geodesicDisc(graph, centre, 2.0, crossable);
  EXPECT_LT(stopped.size(), large.size());
  for (std::int32_t i : stopped) EXPECT_LT(graph.positions[i].x(), 6.0);
  EXPECT_THROW(geodesicDisc(graph, -1, 1.0), Error);
  EXPECT_THROW(geodesicDisc(graph, centre, 1.0, {1, 0}), Error);
}

TEST(ClickPrompt, ConstraintsLetTheClickedFaceKeepItsLabel) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(10, 10));
  // Two neighbouring clicks whose discs overlap: the later disc wins the overlap, but each
  // clicked face keeps its own click's label.
  const std::int32_t a = 100, b = 101;
  const std::vector<std::int8_t> label = clickConstraints(graph, {{a, true}, {b, false}}, 3.0);
  EXPECT_EQ(label[a], 1);
  EXPECT_EQ(label[b], 0);
  for (std::int32_t i : geodesicDisc(graph, b, 3.0))
    if (i != a) EXPECT_EQ(label[i], 0) << i;
  EXPECT_EQ(label[0], -1);  // far away: free
  EXPECT_THROW(clickConstraints(graph, {{graph.numNodes(), true}}, 1.0), Error);
}

// The property the issue asks for: whatever the clicks, in the solver every clicked node gets
// its label, and so does its disc (nodes of no later click's disc).
TEST(ClickPrompt, EveryClickedNodeGetsItsLabelInTheSolver) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 20 + trial * 5;
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(n, 4.0, random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(n, 0.6, random);
    Parameters parameters;
    parameters.keep_largest_component = trial % 2 == 0;
    if (trial % 3 == 0) parameters.hard_background_cost = 2.0;
    parameters.click_radius_links = trial % 4;
    std::uniform_int_distribution<int> node(0, n - 1);
    std::vector<ClickSeed> seeds;
    for (int c = 0; c < 1 + trial % 5; ++c)
      seeds.push_back({node(random), static_cast<bool>(node(random) % 2)});
    const GrabCutSolver solver(graph, parameters);
    const SegmentationResult result = solver.segment(foreground, {}, seeds);
    // The last click on a node decides it.
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      bool last = true;
      for (std::size_t t = s + 1; t < seeds.size(); ++t)
        last = last && seeds[t].node != seeds[s].node;
      if (last)
        EXPECT_EQ(result.labels[seeds[s].node], seeds[s].object ? 1 : 0)
            << "trial " << trial << ", click " << s;
    }
    const std::vector<std::int8_t> constraints = clickConstraints(
        *graph, seeds, parameters.click_radius_links * medianLinkLength(*graph, foreground));
    for (int i = 0; i < n; ++i)
      if (constraints[i] >= 0) EXPECT_EQ(result.labels[i], constraints[i]) << "node " << i;
  }
}

// A background click is evidence, not only a constraint: on a flat grid whose inner square is
// F, a background click at the centre clears more than its disc, and the more the further
// the evidence reaches; without evidence (reach 0) only the disc changes.
TEST(ClickPrompt, BackgroundClickEvidenceClearsMoreThanItsDisc) {
  auto graph = std::make_shared<SurfaceGraph>(buildFaceGraph(testing::grid(24, 24)));
  std::vector<std::uint8_t> inner(graph->numNodes());
  for (std::int32_t i = 0; i < graph->numNodes(); ++i) {
    const Eigen::Vector3d& p = graph->positions[i];
    inner[i] = p.x() > 2 && p.x() < 22 && p.y() > 2 && p.y() < 22;
  }
  const std::int32_t centre = 2 * (12 * 24 + 12);
  auto cleared = [&](double reach) {
    Parameters parameters;
    parameters.click_background_reach = reach;
    parameters.gamma = 0.5;  // a weak smoothness: the box alone takes F's inside
    const GrabCutSolver solver(graph, parameters);
    const std::vector<std::uint8_t> before = solver.segment(inner, {}, {}).labels;
    EXPECT_GT(std::count(before.begin(), before.end(), 1), 100);
    const std::vector<std::uint8_t> after = solver.segment(inner, {}, {{centre, false}}).labels;
    std::int64_t count = 0;
    for (std::size_t i = 0; i < after.size(); ++i) count += before[i] && !after[i];
    EXPECT_EQ(after[centre], 0);
    return count;
  };
  const std::int64_t disc = static_cast<std::int64_t>(
      geodesicDisc(*graph, centre, medianLinkLength(*graph, inner)).size());
  EXPECT_EQ(cleared(0.0), disc);
  const std::int64_t one = cleared(1.0), two = cleared(2.0);
  EXPECT_GT(one, disc);
  EXPECT_GT(two, one);
}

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
// the box cuts through the object and the cut drops it all (docs/evaluation.md), and clicks
// win back only the faces near them (outside the box stays hard background). The IoU never
// falls with a click, and each clicked face has its label.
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
      if (scale == 0.9) EXPECT_LT(iou.front(), 0.1) << "object " << object.label;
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

TEST(ClickPrompt, PromptFileClicksRoundTripAndFailByElement) {
  const std::string camera = R"({"width":640,"height":480,"fx":525,"fy":525,"cx":319.5,"cy":239.5,)"
                             R"("world_to_camera":[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})";
  const std::string boxes = R"({"boxes":[{"camera":)" + camera + R"(,"rect":[10,10,100,100]}])";
  const std::string ok = boxes + R"(,"clicks":[{"camera":)" + camera +
                         R"(,"pixel":[20,30],"object":true},{"camera":)" + camera +
                         R"(,"pixel":[40.5,50],"object":false}]})";
  const Prompt prompt = parsePromptWithClicks(ok, "p.json");
  ASSERT_EQ(prompt.clicks.size(), 2u);
  EXPECT_EQ(prompt.clicks[0].pixel, Eigen::Vector2d(20, 30));
  EXPECT_TRUE(prompt.clicks[0].object);
  EXPECT_FALSE(prompt.clicks[1].object);
  EXPECT_EQ(parsePrompt(ok, "p.json").size(), 1u);
  const Prompt again = parsePromptWithClicks(promptToJson(prompt.boxes, prompt.clicks), "again");
  ASSERT_EQ(again.clicks.size(), 2u);
  EXPECT_EQ(again.clicks[1].pixel, prompt.clicks[1].pixel);
  EXPECT_EQ(again.clicks[1].object, false);
  EXPECT_EQ(again.clicks[1].camera.world_to_camera, prompt.clicks[1].camera.world_to_camera);
  EXPECT_TRUE(parsePromptWithClicks(boxes + "}", "p.json").clicks.empty());
  EXPECT_EQ(promptToJson(prompt.boxes).find("clicks"), std::string::npos);

  const auto expectError = [&](const std::string& clicks, const std::string& phrase) {
    try {
      parsePromptWithClicks(boxes + R"(,"clicks":)" + clicks + "}", "p.json");
      ADD_FAILURE() << "accepted " << clicks;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(phrase), std::string::npos)
          << error.what() << " (wanted: " << phrase << ")";
    }
  };
  const std::string good = R"({"camera":)" + camera + R"(,"pixel":[20,30],"object":true})";
  expectError("{}", "p.json: clicks: expected an array of clicks");
  expectError(
      "[" + good + "," + good + R"(,{"camera":)" + camera + R"(,"pixel":[1],"object":true}])",
      "p.json: clicks[2].pixel: expected an array of 2 numbers");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[1,"a"],"object":true}])",
              "clicks[0].pixel[1]: expected a number");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[1,2]}])",
              "clicks[0]: missing field \"object\"");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[1,2],"object":1}])",
              "clicks[0].object: expected true (object) or false (background)");
  expectError(R"([{"pixel":[1,2],"object":true}])", "clicks[0]: missing field \"camera\"");
  expectError(R"([{"camera":{"width":640},"pixel":[1,2],"object":true}])",
              "clicks[0].camera: missing field \"height\"");
  expectError(R"([{"camera":)" + camera + R"(,"pixel":[700,2],"object":true}])",
              "p.json: click 0: pixel (700.000000, 2.000000) lies outside the 640 x 480 image");
  expectError("[3]", "clicks[0]: expected an object");
}

}  // namespace
}  // namespace grabcut3d
