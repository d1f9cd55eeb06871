// The simulated user of the click protocol: the largest error region, its centre (farthest in
// hops from the region's boundary), and the click from the box's camera, or none when hidden.

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/evaluation/click_simulation.h"
#include "grabcut3d/mesh/picking.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// Face ids of the square [x0, x1) x [y0, y1) of a grid nx wide (two triangles per square).
std::vector<std::int32_t> squares(int nx, int x0, int x1, int y0, int y1) {
  std::vector<std::int32_t> faces;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      faces.push_back(2 * (y * nx + x)), faces.push_back(2 * (y * nx + x) + 1);
  return faces;
}

TEST(ClickSimulation, ClicksTheCentreOfTheLargestErrorRegion) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(20, 20));
  const std::int32_t n = graph.numNodes();
  std::vector<std::uint8_t> truth(n, 0), labels(n, 0);
  // Missed: a 9 x 9 block of the object (162 faces); wrongly taken: a 4 x 4 block (32 faces).
  for (std::int32_t f : squares(20, 2, 11, 2, 11)) truth[f] = 1;
  for (std::int32_t f : squares(20, 14, 18, 14, 18)) labels[f] = 1;
  SimulatedClick click = largestErrorCentre(graph, labels, truth);
  EXPECT_TRUE(click.object);
  EXPECT_EQ(click.region_nodes, 162);
  // The centre square (6, 6) of the block.
  const Eigen::Vector3d p = graph.positions[click.node];
  EXPECT_GE(p.x(), 6.0);
  EXPECT_LE(p.x(), 7.0);
  EXPECT_GE(p.y(), 6.0);
  EXPECT_LE(p.y(), 7.0);
  EXPECT_TRUE(truth[click.node]);

  // Found the block: the false positives are next, clicked as background.
  for (std::int32_t f : squares(20, 2, 11, 2, 11)) labels[f] = 1;
  click = largestErrorCentre(graph, labels, truth);
  EXPECT_FALSE(click.object);
  EXPECT_EQ(click.region_nodes, 32);
  EXPECT_TRUE(labels[click.node] && !truth[click.node]);
  // All right: no click.
  for (std::int32_t f : squares(20, 14, 18, 14, 18)) labels[f] = 0;
  EXPECT_EQ(largestErrorCentre(graph, labels, truth).node, -1);
  EXPECT_THROW(largestErrorCentre(graph, std::vector<std::uint8_t>(3), truth), Error);
}

TEST(ClickSimulation, TheMeshBorderIsBoundaryToo) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(10, 4));
  // Everything missed: the region's only boundary is the border of the mesh; the centre is on
  // the middle line of the strip.
  const std::vector<std::uint8_t> labels(graph.numNodes(), 0), truth(graph.numNodes(), 1);
  const SimulatedClick click = largestErrorCentre(graph, labels, truth);
  EXPECT_EQ(click.region_nodes, graph.numNodes());
  EXPECT_GT(graph.positions[click.node].y(), 1.0);
  EXPECT_LT(graph.positions[click.node].y(), 3.0);
  EXPECT_GT(graph.positions[click.node].x(), 1.0);
  EXPECT_LT(graph.positions[click.node].x(), 9.0);
}

TEST(ClickSimulation, ClickOnNodeProjectsOrGivesUpWhenHidden) {
  MeshArrays mesh = testing::grid(10, 10);
  const SurfaceGraph graph = buildFaceGraph(mesh);
  const MeshView view = viewOfMeshArrays(mesh);
  PinholeCamera camera;  // 10 above the grid's centre, looking down
  camera.world_to_camera << 1, 0, 0, -5, 0, -1, 0, 5, 0, 0, -1, 10, 0, 0, 0, 1;
  const auto click = clickOnNode(view, graph, camera, 57, false);
  ASSERT_TRUE(click.has_value());
  EXPECT_FALSE(click->object);
  EXPECT_EQ(pickFace(view, *click), 57);
  // A camera below the grid, looking further down: the face is behind it.
  PinholeCamera away = camera;
  away.world_to_camera(2, 3) = -10;
  EXPECT_FALSE(clickOnNode(view, graph, away, 57, true).has_value());
  // A second grid above the first hides it.
  const MeshArrays two = testing::withMovedCopy(mesh, Eigen::Vector3f(0, 0, 1));
  const SurfaceGraph two_graph = buildFaceGraph(two);
  EXPECT_FALSE(clickOnNode(viewOfMeshArrays(two), two_graph, camera, 57, true).has_value());
  EXPECT_TRUE(clickOnNode(viewOfMeshArrays(two), two_graph, camera, 57 + 200, true).has_value());
}

}  // namespace
}  // namespace grabcut3d
