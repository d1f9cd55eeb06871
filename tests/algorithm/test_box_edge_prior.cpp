// The box-edge prior: object surface that goes on smoothly past the frustum is found region by
// region, a region entered through a few stray links is not, and the removal is refused where
// the rest would no longer span the box.

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/box_edge_prior.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// A 20 x 20 grid (the plane z = 0); the box's frustum holds x < 15 (initial foreground); D is
// 1 on every link except those crossing the lines x = `crease` (D = 5, a crease).
struct Scene {
  SurfaceGraph graph;
  EdgeWeights weights;
  std::vector<std::uint8_t> inside;

  explicit Scene(std::vector<double> creases) : graph(buildFaceGraph(testing::grid(20, 20))) {
    inside.resize(graph.numNodes());
    for (int i = 0; i < graph.numNodes(); ++i) inside[i] = graph.positions[i].x() < 15.0;
    weights.distance.assign(graph.neighbors.size(), 1.0);
    for (int i = 0; i < graph.numNodes(); ++i)
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const double a = graph.positions[i].x(), b = graph.positions[graph.neighbors[k]].x();
        for (double x : creases)
          if ((a - x) * (b - x) < 0) weights.distance[k] = 5.0;
      }
  }
  std::vector<std::uint8_t> where(double x_min, double x_max) const {
    std::vector<std::uint8_t> mask(graph.numNodes());
    for (int i = 0; i < graph.numNodes(); ++i)
      mask[i] = graph.positions[i].x() >= x_min && graph.positions[i].x() < x_max;
    return mask;
  }
};

// A camera above the grid looking down: pixel (u, v) = (2 x + 100, 2 y + 100); the box is the
// grid's image, [100, 140] x [100, 140].
BoxPrompt boxAboveTheGrid() {
  BoxPrompt box;
  box.camera.fx = box.camera.fy = 20.0;
  box.camera.cx = box.camera.cy = 100.0;
  box.camera.world_to_camera(2, 3) = 10.0;
  box.rect = {100.0, 100.0, 140.0, 140.0};
  return box;
}

TEST(BoxEdgePrior, TheSurfaceCutByTheBoxIsFoundUpToItsCrease) {
  // The object label runs from x = 5 to the frustum's side at 15; a crease at x = 10 separates
  // the target (5..10) from a neighbour that goes on past the box (10..15 and beyond).
  const Scene scene({10.0});
  const auto labels = scene.where(5.0, 15.0);
  const auto crossing =
      surfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, 1.5, 0.5);
  EXPECT_EQ(crossing, scene.where(10.0, 15.0));
  // A crease the flood may cross is no crease.
  EXPECT_EQ(surfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, 6.0, 0.5),
            labels);
  // The cut leaves a band of background next to the frustum's side: the flood goes through it.
  const auto behind_a_band = scene.where(5.0, 13.0);
  EXPECT_EQ(
      surfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, behind_a_band, 1.5, 0.5),
      scene.where(10.0, 13.0));
}

TEST(BoxEdgePrior, ARegionEnteredThroughAFewStrayLinksIsNotASurfaceTheBoxCuts) {
  // The object (5..14) is walled off from the box's side by a crease at x = 14, except for one
  // link: the flood would take it whole through that gap, but two entries are too few for its
  // 180 nodes.
  Scene scene({14.0});
  const auto labels = scene.where(5.0, 14.0);
  int gaps = 0;
  for (int i = 0; i < scene.graph.numNodes() && gaps == 0; ++i)
    for (std::int64_t k = scene.graph.offsets[i]; k < scene.graph.offsets[i + 1]; ++k)
      if (labels[i] && scene.weights.distance[k] > 1.0 && gaps == 0) {
        scene.weights.distance[k] = 1.0;
        const int j = scene.graph.neighbors[k];
        for (std::int64_t r = scene.graph.offsets[j]; r < scene.graph.offsets[j + 1]; ++r)
          if (scene.graph.neighbors[r] == i) scene.weights.distance[r] = 1.0;
        ++gaps;
      }
  ASSERT_EQ(gaps, 1);
  const auto crossing =
      surfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, 1.5, 0.5);
  EXPECT_EQ(std::count(crossing.begin(), crossing.end(), 1), 0);
  // With no demand on the entries the stray link floods it all.
  EXPECT_EQ(surfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, 1.5, 0.0),
            labels);
}

TEST(BoxEdgePrior, BoxSpanAndTheRefusal) {
  const Scene scene({10.0});
  const std::vector<BoxPrompt> boxes = {boxAboveTheGrid()};
  // Faces from x = 5 to 10 (centroids within a third of a unit of the ends), all of y.
  const double span = boxSpan(scene.graph.positions, scene.where(5.0, 10.0), boxes);
  EXPECT_GT(span, 4.0 / 20.0);
  EXPECT_LT(span, 6.0 / 20.0);
  EXPECT_DOUBLE_EQ(boxSpan(scene.graph.positions, scene.where(30.0, 40.0), boxes), 0.0);
  EXPECT_DOUBLE_EQ(boxSpan(scene.graph.positions, scene.where(5.0, 10.0), {}), 1.0);

  const auto labels = scene.where(5.0, 15.0);
  // Accepted when what remains (5..10) spans enough, refused when it does not.
  EXPECT_EQ(
      dropSurfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, boxes, 1.5, 0.2),
      scene.where(5.0, 10.0));
  EXPECT_EQ(
      dropSurfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, boxes, 1.5, 0.5),
      labels);
  // Refused too when it would take an object click's node.
  int clicked = -1;
  for (int i = 0; i < scene.graph.numNodes() && clicked < 0; ++i)
    if (scene.graph.positions[i].x() > 12.0 && labels[i]) clicked = i;
  EXPECT_EQ(dropSurfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, boxes, 1.5,
                                      0.2, {clicked}),
            labels);
  EXPECT_THROW(dropSurfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, boxes,
                                         1.5, 0.2, {-1}),
               Error);
  EXPECT_THROW(surfaceCrossingTheBox(scene.graph, scene.weights, scene.inside,
                                     std::vector<std::uint8_t>(3, 1), 1.5, 0.5),
               Error);
}

// The prior as a stage: without boxes or at distance 0 it passes the labels through; with them
// it is dropSurfaceCrossingTheBox.
TEST(BoxEdgePrior, TheStageIsTheDropWhereActive) {
  const Scene scene({10.0});
  const auto labels = scene.where(5.0, 15.0);
  const std::vector<BoxPrompt> boxes = {boxAboveTheGrid()}, none;
  Parameters::BoxEdge parameters;
  const BoxEdgePrior active(scene.graph, scene.weights, scene.inside, boxes, parameters, {});
  EXPECT_TRUE(active.active());
  EXPECT_EQ(active.apply(labels),
            dropSurfaceCrossingTheBox(scene.graph, scene.weights, scene.inside, labels, boxes,
                                      parameters.max_distance, parameters.min_span));
  EXPECT_FALSE(
      BoxEdgePrior(scene.graph, scene.weights, scene.inside, none, parameters, {}).active());
  EXPECT_EQ(
      BoxEdgePrior(scene.graph, scene.weights, scene.inside, none, parameters, {}).apply(labels),
      labels);
  parameters.max_distance = 0.0;
  EXPECT_EQ(
      BoxEdgePrior(scene.graph, scene.weights, scene.inside, boxes, parameters, {}).apply(labels),
      labels);
}

}  // namespace
}  // namespace grabcut3d
