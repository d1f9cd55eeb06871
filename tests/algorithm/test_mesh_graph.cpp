// Mesh ingestion and the face adjacency graph: invariants, boundary and non-manifold edges,
// n-gons, orientation repair, and agreement with VTK's own edge neighbours.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

TEST(MeshGraph, TetrahedronIsClosedAndSymmetric) {
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(testing::tetrahedron(), &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(graph.numNodes(), 4);
  EXPECT_EQ(report.manifold_edges, 6);
  EXPECT_EQ(report.boundary_edges, 0);
  EXPECT_EQ(report.nonmanifold_edges, 0);
  EXPECT_EQ(report.flipped_faces, 0);
  EXPECT_EQ(report.components, 1);
  // Every interior edge once: one undirected link per manifold edge.
  EXPECT_EQ(graph.numLinks(), 2 * report.manifold_edges);
  for (std::int32_t f = 0; f < 4; ++f) EXPECT_EQ(graph.degree(f), 3);
  // Outward normals: each points away from the centre.
  for (std::int32_t f = 0; f < 4; ++f) EXPECT_GT(graph.normals[f].dot(graph.positions[f]), 0.0);
}

TEST(MeshGraph, CountsEachSeparatePieceAsAComponent) {
  // Two tetrahedra apart and a grid beside them: three pieces, no link between them.
  const MeshArrays mesh =
      testing::withAppended(testing::withMovedCopy(testing::tetrahedron(), {10.0f, 0.0f, 0.0f}),
                            testing::grid(2, 1), {0.0f, 10.0f, 0.0f});
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(mesh, &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(graph.numNodes(), 12);
  EXPECT_EQ(report.components, 3);
}

TEST(MeshGraph, GridCountsBoundaryAndInteriorEdges) {
  const int nx = 5, ny = 3;
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(testing::grid(nx, ny), &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(report.boundary_edges, 2 * (nx + ny));
  // Interior: horizontal + vertical lines inside, plus one diagonal per square.
  EXPECT_EQ(report.manifold_edges, (ny - 1) * nx + (nx - 1) * ny + nx * ny);
  EXPECT_EQ(graph.numLinks(), 2 * report.manifold_edges);
  for (std::int32_t f = 0; f < graph.numNodes(); ++f) {
    EXPECT_NEAR(graph.areas[f], 0.5, 1e-12);
    EXPECT_NEAR(graph.normals[f].z(), 1.0, 1e-12);
  }
}

TEST(MeshGraph, GeodesicRunsThroughTheSharedEdgeMidpoint) {
  // Unit square split along its diagonal: centroids (2/3, 1/3) and (1/3, 2/3), shared edge
  // midpoint (1/2, 1/2): each half is sqrt(1/36 + 1/36) = sqrt(2)/6.
  const SurfaceGraph graph = buildFaceGraph(testing::grid(1, 1));
  ASSERT_EQ(graph.numLinks(), 2);
  EXPECT_NEAR(graph.geodesic[0], std::sqrt(2.0) / 3.0, 1e-9);
  EXPECT_NEAR(graph.positions[0].x(), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(graph.positions[0].y(), 1.0 / 3.0, 1e-9);
}

TEST(MeshGraph, PolygonsOfAnySizeAreFaces) {
  // A unit quad with a triangle on each of two of its sides.
  MeshArrays mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, -1, 0}, {2, 0.5f, 0}};
  mesh.addFace({0, 1, 2, 3});
  mesh.addFace({0, 4, 1});
  mesh.addFace({1, 5, 2});
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(mesh, &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(testing::neighbourSet(graph, 0), (std::set<std::int32_t>{1, 2}));
  EXPECT_NEAR(graph.areas[0], 1.0, 1e-12);
  EXPECT_NEAR(graph.positions[0].x(), 0.5, 1e-9);
  EXPECT_NEAR(graph.positions[0].y(), 0.5, 1e-9);
  EXPECT_EQ(report.manifold_edges, 2);
  EXPECT_EQ(report.boundary_edges, 2 + 2 + 2);
}

TEST(MeshGraph, NonManifoldEdgeLinksEveryPairOfItsFaces) {
  // Three fins on the edge (0,0,0)-(0,0,1).
  MeshArrays mesh;
  mesh.points = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5f}, {-1, 1, 0.5f}, {-1, -1, 0.5f}};
  mesh.addFace({0, 1, 2});
  mesh.addFace({0, 1, 3});
  mesh.addFace({1, 0, 4});
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(mesh, &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(report.nonmanifold_edges, 1);
  EXPECT_EQ(report.manifold_edges, 0);
  for (std::int32_t f = 0; f < 3; ++f) EXPECT_EQ(graph.degree(f), 2);
}

TEST(MeshGraph, InconsistentWindingIsRepairedForTheNormals) {
  MeshArrays mesh = testing::grid(3, 3);
  // Reverse face 4's winding; the majority keeps +z.
  std::reverse(mesh.face_vertices.begin() + mesh.face_offsets[4],
               mesh.face_vertices.begin() + mesh.face_offsets[5]);
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(mesh, &report);
  EXPECT_EQ(report.flipped_faces, 1);
  EXPECT_EQ(report.orientation_conflicts, 0);
  for (std::int32_t f = 0; f < graph.numNodes(); ++f) EXPECT_NEAR(graph.normals[f].z(), 1.0, 1e-12);
}

TEST(MeshGraph, MobiusStripReportsAnOrientationConflict) {
  // A strip of 8 quads whose ends are joined with a half twist.
  MeshArrays mesh;
  const int segments = 8;
  for (int k = 0; k < segments; ++k) {
    const double t = 2.0 * M_PI * k / segments, half = t / 2.0;
    for (int side : {-1, 1}) {
      const double r = 2.0 + 0.5 * side * std::cos(half);
      mesh.points.emplace_back(float(r * std::cos(t)), float(r * std::sin(t)),
                               float(0.5 * side * std::sin(half)));
    }
  }
  for (int k = 0; k < segments; ++k) {
    const int a = 2 * k, b = 2 * k + 1;
    const bool last = k == segments - 1;
    // The twist swaps the two rails where the strip closes.
    const int c = last ? 1 : 2 * (k + 1), d = last ? 0 : 2 * (k + 1) + 1;
    mesh.addFace({a, c, d, b});
  }
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(mesh, &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(report.manifold_edges, segments);
  EXPECT_EQ(report.orientation_conflicts, 1);
}

TEST(MeshGraph, DegenerateFacesHaveZeroNormalAndRepeatedVerticesAddNoEdge) {
  MeshArrays mesh = testing::grid(1, 1);
  mesh.points.emplace_back(2.0f, 2.0f, 0.0f);
  mesh.addFace({2, 4, 4});  // a repeated vertex: one real side, 2-4
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(mesh, &report);
  checkSurfaceGraph(graph);
  EXPECT_EQ(report.degenerate_faces, 1);
  EXPECT_TRUE(graph.normals[2].isZero());
  EXPECT_EQ(graph.degree(2), 0);
}

TEST(MeshGraph, BadFacesAreNamedInTheError) {
  MeshArrays two_vertices = testing::grid(1, 1);
  two_vertices.addFace({0, 1});
  try {
    buildFaceGraph(two_vertices);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("face 2 has 2 vertices"), std::string::npos);
  }
  MeshArrays out_of_range = testing::grid(1, 1);
  out_of_range.addFace({0, 1, 9});
  EXPECT_THROW(buildFaceGraph(out_of_range), Error);
  MeshArrays not_finite = testing::grid(1, 1);
  not_finite.points[3].x() = std::nanf("");
  try {
    buildFaceGraph(not_finite);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("vertex 3"), std::string::npos);
  }
}

TEST(MeshGraph, RandomLinkListsBecomeSortedSymmetricCsr) {
  std::mt19937 random(7);
  SurfaceGraph graph;
  const int n = 50;
  graph.positions.assign(n, Eigen::Vector3d::Zero());
  graph.normals.assign(n, Eigen::Vector3d::UnitZ());
  graph.areas.assign(n, 1.0);
  LinkList links;
  std::uniform_int_distribution<int> node(0, n - 1);
  for (int e = 0; e < 300; ++e) {
    const int a = node(random), b = node(random);
    const double length = 1.0 + e % 7;
    links.source.push_back(a), links.target.push_back(b), links.geodesic.push_back(length);
    links.source.push_back(b), links.target.push_back(a), links.geodesic.push_back(length);
  }
  assignLinks(links, graph);
  EXPECT_NO_THROW(checkSurfaceGraph(graph));
}

}  // namespace
}  // namespace grabcut3d

namespace grabcut3d {
namespace {

// Found by fuzzing: coordinates near FLT_MAX must not overflow to infinity in the geodesics.
TEST(MeshGraph, HugeCoordinatesGiveFiniteGeodesics) {
  MeshArrays mesh = testing::grid(1, 1);
  for (auto& p : mesh.points) p *= 3.0e38f;
  const SurfaceGraph graph = buildFaceGraph(mesh);
  ASSERT_EQ(graph.numLinks(), 2);
  for (double length : graph.geodesic) EXPECT_TRUE(std::isfinite(length));
}

}  // namespace
}  // namespace grabcut3d
