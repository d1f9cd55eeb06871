// The component filter: one connected part of the object is kept, the one of largest weight;
// with hole bridging, parts on separate pieces of the surface that come close count as one.

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/geodesic.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// Copies of the 4 x 4 grid, copy c moved by c * step: separate pieces of one graph (no face
// of one shares an edge with another).
SurfaceGraph gridCopies(int copies, const Eigen::Vector3f& step) {
  const MeshArrays piece = testing::grid(4, 4);
  MeshArrays mesh;
  for (int c = 0; c < copies; ++c) {
    const auto first = static_cast<std::int32_t>(mesh.points.size());
    for (const Eigen::Vector3f& p : piece.points) mesh.points.push_back(p + float(c) * step);
    for (std::int64_t f = 0; f < piece.numFaces(); ++f) {
      for (std::int64_t k = piece.face_offsets[f]; k < piece.face_offsets[f + 1]; ++k)
        mesh.face_vertices.push_back(first + piece.face_vertices[k]);
      mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_vertices.size()));
    }
  }
  return buildFaceGraph(mesh);
}

// Copies side by side along x, `gap` apart.
SurfaceGraph gridsInARow(int copies, double gap) {
  return gridCopies(copies, Eigen::Vector3f(static_cast<float>(4 + gap), 0, 0));
}

std::int64_t count(const std::vector<std::uint8_t>& mask) {
  std::int64_t n = 0;
  for (auto m : mask) n += m;
  return n;
}

TEST(ComponentFilter, KeepsThePartOfLargestWeight) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(8, 1));
  // Faces 0-3 and 10-15 are object, 4-9 background: two parts of one piece.
  std::vector<std::uint8_t> labels(graph.numNodes(), 0);
  for (int f : {0, 1, 2, 3, 10, 11, 12, 13, 14, 15}) labels[f] = 1;
  std::vector<double> weight(graph.numNodes(), 1.0);
  std::vector<std::uint8_t> kept = keepLargestComponent(graph, labels, weight);
  EXPECT_EQ(count(kept), 6);
  EXPECT_TRUE(kept[12]);
  weight[0] = 10.0;  // the smaller part now weighs more
  kept = keepLargestComponent(graph, labels, weight);
  EXPECT_EQ(count(kept), 4);
  EXPECT_TRUE(kept[0]);
  // A background-labelled strip is evidence, not a hole: no bridging across it, however wide.
  kept = keepLargestComponent(graph, labels, weight, 100.0);
  EXPECT_EQ(count(kept), 4);
}

TEST(ComponentFilter, KeepsThePartsOfObjectClicksToo) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(8, 1));
  // Three parts: 0-3, 6-7 and 10-15; the heaviest (10-15) is kept, and so is the part of the
  // clicked face 7, but not 0-3; a click on a background face keeps nothing more.
  std::vector<std::uint8_t> labels(graph.numNodes(), 0);
  for (int f : {0, 1, 2, 3, 6, 7, 10, 11, 12, 13, 14, 15}) labels[f] = 1;
  const std::vector<double> weight(graph.numNodes(), 1.0);
  std::vector<std::uint8_t> kept = keepLargestComponent(graph, labels, weight, 0.0, {7, 8});
  EXPECT_EQ(count(kept), 8);
  EXPECT_TRUE(kept[6] && kept[7] && kept[12]);
  EXPECT_FALSE(kept[0] || kept[8]);
  EXPECT_THROW(keepLargestComponent(graph, labels, weight, 0.0, {-1}), Error);
}

TEST(ComponentFilter, TiesGoToThePartWithTheSmallestNode) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(8, 1));
  std::vector<std::uint8_t> labels(graph.numNodes(), 0);
  for (int f : {0, 1, 2, 3, 12, 13, 14, 15}) labels[f] = 1;
  const std::vector<std::uint8_t> kept =
      keepLargestComponent(graph, labels, std::vector<double>(graph.numNodes(), 1.0));
  EXPECT_EQ(count(kept), 4);
  EXPECT_TRUE(kept[0]);
}

TEST(ComponentFilter, BridgesHolesBetweenPiecesOnlyWhenClose) {
  // Nearest centroids of neighbouring copies: sqrt((gap + 2/3)^2 + (1/3)^2), 2.687 for gap 2.
  const SurfaceGraph graph = gridsInARow(2, 2.0);
  ASSERT_EQ(graph.numNodes(), 64);
  const std::vector<std::uint8_t> all(64, 1);
  std::vector<double> weight(64, 1.0);
  weight[40] = 2.0;  // the second copy is heavier
  std::vector<std::uint8_t> kept = keepLargestComponent(graph, all, weight, 0.0);
  EXPECT_EQ(count(kept), 32);
  EXPECT_TRUE(kept[40] && !kept[0]);
  EXPECT_EQ(count(keepLargestComponent(graph, all, weight, 2.6)), 32);
  EXPECT_EQ(count(keepLargestComponent(graph, all, weight, 2.75)), 64);
}

TEST(ComponentFilter, BridgesChainsButOffersOnlyEachPiecesHeaviestPart) {
  const SurfaceGraph graph = gridsInARow(3, 1.0);  // neighbours 1.7 apart, ends 6.7 apart
  std::vector<std::uint8_t> labels(graph.numNodes(), 1);
  EXPECT_EQ(count(keepLargestComponent(graph, labels, {}, 2.0)), 96);  // 0 -> 1 -> 2
  // Split the middle copy into a near-left and a heavier far-right part: the heavier one is
  // the middle piece's candidate, and it is too far from copy 0 to be bridged.
  for (std::int32_t f = 32; f < 64; ++f) {
    const double x = graph.positions[f].x();
    if (x > 6.5 && x < 7.5) labels[f] = 0;  // a background strip across the middle copy
  }
  std::vector<double> weight(graph.numNodes(), 1.0);
  for (std::int32_t f = 0; f < 32; ++f) weight[f] = 10.0;  // copy 0 is kept first
  for (std::int32_t f = 32; f < 64; ++f)
    if (graph.positions[f].x() > 7.5) weight[f] = 5.0;
  const std::vector<std::uint8_t> kept = keepLargestComponent(graph, labels, weight, 2.0);
  for (std::int32_t f = 32; f < 64; ++f)
    if (graph.positions[f].x() < 6.5) EXPECT_FALSE(kept[f]) << "face " << f;
  // The far-right part of the middle copy is within 2 of copy 2, but copy 2 is only reached
  // through it, and it is not near copy 0: neither is kept.
  EXPECT_EQ(count(kept), 32);
}

TEST(ComponentFilter, BridgesOnlyBetweenBorderNodes) {
  // Two parallel plates 0.5 apart: every face of one is near a face of the other.
  const SurfaceGraph graph = gridCopies(2, Eigen::Vector3f(0, 0, 0.5f));
  ASSERT_EQ(graph.numNodes(), 64);
  std::vector<std::uint8_t> labels(64, 1);
  EXPECT_EQ(count(keepLargestComponent(graph, labels, {}, 1.0)), 64);
  // Without its border faces (fewer than three links), the lower plate's part faces no hole:
  // its interior lies close to the upper plate, but that is no reason to bridge.
  int interior = 0;
  for (std::int32_t f = 0; f < 32; ++f) {
    labels[f] = graph.degree(f) == 3;
    interior += labels[f];
  }
  ASSERT_GT(interior, 0);
  ASSERT_LT(interior, 32);
  EXPECT_EQ(count(keepLargestComponent(graph, labels, {}, 1.0)), 32);
}

TEST(ComponentFilter, MedianLinkLengthAndBadInput) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(4, 4));
  const double median = medianLinkLength(graph);
  EXPECT_GT(median, 0.4);
  EXPECT_LT(median, 1.0);
  EXPECT_EQ(medianLinkLength(SurfaceGraph()), 0.0);
  const std::vector<std::uint8_t> labels(graph.numNodes(), 1);
  EXPECT_THROW(keepLargestComponent(graph, labels, {}, -1.0), Error);
  EXPECT_THROW(keepLargestComponent(graph, std::vector<std::uint8_t>(3, 1)), Error);
}

// The filter as a stage: off, the labels pass through; on, it is keepLargestComponent with the
// data term's costs times the visibility factors as the parts' weights.
TEST(ComponentFilter, TheStageWeighsPartsByTheDataTermTimesVisibility) {
  const SurfaceGraph graph = gridsInARow(2, 1.0);
  const std::vector<std::uint8_t> labels(graph.numNodes(), 1);
  DataTerm data;
  data.background_cost.assign(graph.numNodes(), 1.0);
  const std::int32_t piece = graph.numNodes() / 2;
  for (std::int32_t i = 0; i < piece; ++i) data.background_cost[i] = 2.0;  // the first piece
  Parameters::ComponentFilter off;
  off.enabled = false;
  EXPECT_EQ(ComponentFilter(graph, off, 1.0, {}, {}).apply(labels, data, ColourTerm()), labels);
  Parameters::ComponentFilter on;
  on.hole_bridge_links = 0.0;
  const std::vector<std::uint8_t> first =
      ComponentFilter(graph, on, 1.0, {}, {}).apply(labels, data, ColourTerm());
  EXPECT_EQ(first, keepLargestComponent(graph, labels, data.background_cost));
  EXPECT_EQ(count(first), piece);
  EXPECT_EQ(first[0], 1);
  // Hide the first piece: the second one wins.
  std::vector<double> visibility(graph.numNodes(), 1.0);
  for (std::int32_t i = 0; i < piece; ++i) visibility[i] = 0.25;
  const std::vector<std::uint8_t> second =
      ComponentFilter(graph, on, 1.0, visibility, {}).apply(labels, data, ColourTerm());
  EXPECT_EQ(second[0], 0);
  EXPECT_EQ(count(second), piece);
}

}  // namespace
}  // namespace grabcut3d
