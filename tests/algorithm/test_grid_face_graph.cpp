// The grid face graph built by index arithmetic: the graph buildFaceGraph makes of the same
// triangles, bit for bit, on random triangulations of random depth grids and their subsets;
// bad faces are refused, and a reused builder gives the same graph again.

#include <gtest/gtest.h>

#include <random>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/grid_face_graph.h"
#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d {
namespace {

// A random depth grid of width x height pixels, each quad triangulated as OrganizedFastMesh can:
// nothing, one triangle, or the two triangles of one cut; `keep` is the chance a face is kept
// (a subset of the faces, like a box region).
GridMesh randomGrid(std::int32_t width, std::int32_t height, unsigned seed, double keep) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> depth(0.5f, 3.0f);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  GridMesh grid;
  grid.width = width;
  grid.height = height;
  for (std::int32_t v = 0; v < height; ++v) {
    for (std::int32_t u = 0; u < width; ++u) {
      const float z = depth(random);
      grid.points.emplace_back((u - 0.5f * width) * z / 525.0f, (v - 0.5f * height) * z / 525.0f,
                               z);
    }
  }
  using T = GridTriangle;
  for (std::int32_t y = 0; y + 1 < height; ++y) {
    for (std::int32_t x = 0; x + 1 < width; ++x) {
      const std::int32_t quad = y * width + x;
      std::vector<T> kinds;
      switch (random() % 7) {
        case 0:
          break;
        case 1:
          kinds = {T::kRightCutUpper, T::kRightCutLower};
          break;
        case 2:
          kinds = {T::kLeftCutUpper, T::kLeftCutLower};
          break;
        default:
          kinds = {static_cast<T>(random() % 4)};
      }
      for (T kind : kinds)
        if (unit(random) < keep) grid.addFace(quad, kind);
    }
  }
  return grid;
}

void expectSameGraph(const SurfaceGraph& expected, const SurfaceGraph& actual) {
  ASSERT_EQ(expected.numNodes(), actual.numNodes());
  ASSERT_EQ(expected.offsets, actual.offsets);
  ASSERT_EQ(expected.neighbors, actual.neighbors);
  // Bit for bit: EXPECT_EQ on doubles is exact.
  for (std::int64_t k = 0; k < expected.numLinks(); ++k)
    ASSERT_EQ(expected.geodesic[k], actual.geodesic[k]) << "link " << k;
  for (std::int32_t f = 0; f < expected.numNodes(); ++f) {
    ASSERT_EQ(expected.positions[f], actual.positions[f]) << "face " << f;
    ASSERT_EQ(expected.normals[f], actual.normals[f]) << "face " << f;
    ASSERT_EQ(expected.areas[f], actual.areas[f]) << "face " << f;
  }
}

TEST(GridFaceGraph, EqualsTheGenericBuilderOnRandomGrids) {
  GridFaceGraphBuilder builder;  // reused: its tables must come back clean every time
  SurfaceGraph graph;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridMesh grid = randomGrid(3 + seed * 5 % 29, 2 + seed * 7 % 23, seed, 1.0);
    MeshTopologyReport report;
    const SurfaceGraph expected = buildFaceGraph(toMeshArrays(grid), &report);
    EXPECT_EQ(report.flipped_faces, 0);
    EXPECT_EQ(report.nonmanifold_edges, 0);
    builder.build(grid, graph);
    checkSurfaceGraph(graph);
    expectSameGraph(expected, graph);
  }
}

TEST(GridFaceGraph, EqualsTheGenericBuilderOnSubsetsOfFaces) {
  GridFaceGraphBuilder builder;
  SurfaceGraph graph;
  for (unsigned seed = 20; seed < 30; ++seed) {
    const GridMesh grid = randomGrid(40, 30, seed, 0.8);
    builder.build(grid, graph);
    expectSameGraph(buildFaceGraph(toMeshArrays(grid)), graph);
  }
}

TEST(GridFaceGraph, LinksAFullQuadGridLikeAMesh) {
  // 3 x 3 pixels, all four quads cut right: 8 faces, 8 interior edges.
  GridMesh grid;
  grid.width = grid.height = 3;
  for (std::int32_t v = 0; v < 3; ++v)
    for (std::int32_t u = 0; u < 3; ++u) grid.points.emplace_back(float(u), float(v), 1.0f);
  for (std::int32_t quad : {0, 1, 3, 4}) {
    grid.addFace(quad, GridTriangle::kRightCutUpper);
    grid.addFace(quad, GridTriangle::kRightCutLower);
  }
  SurfaceGraph graph;
  GridFaceGraphBuilder().build(grid, graph);
  checkSurfaceGraph(graph);
  EXPECT_EQ(graph.numNodes(), 8);
  EXPECT_EQ(graph.numLinks(), 2 * 8);
  // The upper triangle of quad 0 touches its lower one and the lower one of quad 1.
  EXPECT_EQ(std::vector<std::int32_t>(graph.neighbors.begin(), graph.neighbors.begin() + 2),
            (std::vector<std::int32_t>{1, 3}));
  for (std::int32_t f = 0; f < 8; ++f) EXPECT_NEAR(graph.areas[f], 0.5, 1e-12);
}

TEST(GridFaceGraph, RefusesFacesOutsideTheGridAndSidesClaimedTwice) {
  GridMesh grid;
  grid.width = grid.height = 3;
  grid.points.assign(9, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
  grid.addFace(2, GridTriangle::kRightCutUpper);  // x = 2: the last column has no quad
  GridFaceGraphBuilder builder;
  SurfaceGraph graph;
  EXPECT_THROW(builder.build(grid, graph), Error);
  grid.clearFaces();
  grid.addFace(0, GridTriangle::kRightCutUpper);
  grid.addFace(0, GridTriangle::kLeftCutUpper);  // both claim the top side of quad 0
  try {
    builder.build(grid, graph);
    FAIL() << "two cuts in one quad were accepted";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("claim the same side of quad 0"), std::string::npos)
        << error.what();
  }
  // The builder recovers: its tables were cleaned up after the error.
  grid.clearFaces();
  grid.addFace(0, GridTriangle::kLeftCutUpper);
  grid.addFace(0, GridTriangle::kLeftCutLower);
  builder.build(grid, graph);
  EXPECT_EQ(graph.numLinks(), 2);
  grid.points.pop_back();
  EXPECT_THROW(builder.build(grid, graph), Error);
}

}  // namespace
}  // namespace grabcut3d
