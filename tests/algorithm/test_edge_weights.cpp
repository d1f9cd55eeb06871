// Edge weights: convex against concave on hand-made hinges, the angular and geodesic terms,
// and the normalisation over the region.

#include <gtest/gtest.h>

#include <cmath>

#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/normal_filter.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

TEST(EdgeWeights, ValleyIsConcaveAndRidgeIsConvex) {
  const double angle = 0.4;
  const SurfaceGraph valley = buildFaceGraph(testing::hinge(angle));
  const SurfaceGraph ridge = buildFaceGraph(testing::hinge(-angle));
  EXPECT_FALSE(
      isConvexLink(valley.normals[0], valley.positions[0], valley.normals[1], valley.positions[1]));
  EXPECT_TRUE(
      isConvexLink(ridge.normals[0], ridge.positions[0], ridge.normals[1], ridge.positions[1]));
  // The normals meet at 2 * angle: d_theta = mu (1 - cos(2 angle)).
  const Parameters parameters;
  const double expected = 1.0 - std::cos(2.0 * angle);
  EXPECT_NEAR(angularDistance(valley.normals[0], valley.positions[0], valley.normals[1],
                              valley.positions[1], parameters),
              parameters.energy.mu_concave * expected, 1e-6);
  EXPECT_NEAR(angularDistance(ridge.normals[0], ridge.positions[0], ridge.normals[1],
                              ridge.positions[1], parameters),
              parameters.energy.mu_convex * expected, 1e-6);
}

TEST(EdgeWeights, ConvexityIsSymmetricAndCoplanarIsFree) {
  const SurfaceGraph ridge = buildFaceGraph(testing::hinge(-0.3));
  EXPECT_EQ(
      isConvexLink(ridge.normals[0], ridge.positions[0], ridge.normals[1], ridge.positions[1]),
      isConvexLink(ridge.normals[1], ridge.positions[1], ridge.normals[0], ridge.positions[0]));
  const SurfaceGraph flat = buildFaceGraph(testing::hinge(0.0));
  EXPECT_DOUBLE_EQ(angularDistance(flat.normals[0], flat.positions[0], flat.normals[1],
                                   flat.positions[1], Parameters{}),
                   0.0);
  // A degenerate face (zero normal) carries no crease.
  EXPECT_DOUBLE_EQ(
      angularDistance(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                      Eigen::Vector3d::UnitX(), Parameters{}),
      0.0);
}

TEST(EdgeWeights, DistanceCombinesTheNormalisedTerms) {
  // A strip: a flat grid with its last column folded up into a valley.
  MeshArrays mesh = testing::grid(4, 1);
  for (auto& p : mesh.points) {
    if (p.x() > 3.5f) p = Eigen::Vector3f(3.0f + 0.5f, p.y(), 0.866f);
  }
  const SurfaceGraph graph = buildFaceGraph(mesh);
  Parameters parameters;
  parameters.normal_filter.iterations = 0;  // the formula on the raw normals
  const EdgeWeights weights = computeEdgeWeights(graph, parameters, {});
  ASSERT_EQ(weights.distance.size(), graph.neighbors.size());
  double geodesic_sum = 0, angular_sum = 0;
  int links = 0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      if (i > j) continue;
      geodesic_sum += graph.geodesic[k];
      angular_sum += angularDistance(graph.normals[i], graph.positions[i], graph.normals[j],
                                     graph.positions[j], parameters);
      ++links;
    }
  }
  EXPECT_EQ(weights.normalising_links, links);
  EXPECT_NEAR(weights.mean_geodesic, geodesic_sum / links, 1e-12);
  EXPECT_NEAR(weights.mean_angular, angular_sum / links, 1e-12);
  double folded_distance = 0.0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      const double angular = angularDistance(graph.normals[i], graph.positions[i], graph.normals[j],
                                             graph.positions[j], parameters);
      const double expected = parameters.energy.alpha * graph.geodesic[k] / weights.mean_geodesic +
                              (1 - parameters.energy.alpha) * angular / weights.mean_angular;
      EXPECT_NEAR(weights.distance[k], expected, 1e-9);
      EXPECT_NEAR(weights.smoothness[k], std::exp(-expected / parameters.energy.sigma_v), 1e-9);
      if (angular > 0) folded_distance = std::max(folded_distance, weights.distance[k]);
    }
  }
  // The crease is far more "distant" than the flat links.
  EXPECT_GT(folded_distance, 3.0);
}

TEST(EdgeWeights, NormalisersComeFromTheRegion) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(6, 6));
  std::vector<std::uint8_t> region(graph.numNodes(), 0);
  region[0] = 1;  // the corner triangle: two links
  const EdgeWeights weights = computeEdgeWeights(graph, Parameters{}, region);
  EXPECT_EQ(weights.normalising_links, graph.degree(0));
  // Flat: the angular mean is zero, so the angular term is dropped, not divided by zero.
  EXPECT_EQ(weights.mean_angular, 0.0);
  for (double d : weights.distance) EXPECT_TRUE(std::isfinite(d));
}

}  // namespace
}  // namespace grabcut3d

namespace grabcut3d {
namespace {

// Terraced surfaces (a depth camera's quantised depth: flat terraces and steps between them)
// get filtered normals (normal_filter.h); others keep theirs: on a clean folded sheet (terraces,
// hardly a step) and on a grid with noise on every vertex (steps, no terraces) the defaults
// give the raw normals' weights exactly, on the terraced grid a smaller mean d_theta; and a
// region too small for the passes gets none (|region| / 64).
TEST(EdgeWeights, NormalsAreFilteredOnTerracedSurfacesOnly) {
  Parameters raw;
  raw.normal_filter.iterations = 0;
  const Parameters defaults;
  ASSERT_GT(defaults.normal_filter.iterations, 0);
  auto same = [&](const SurfaceGraph& graph, const std::vector<std::uint8_t>& region) {
    const EdgeWeights weights = computeEdgeWeights(graph, defaults, region);
    EXPECT_FALSE(computeEdgeWeights(graph, raw, region).normals_filtered);
    // The flag says what happened: set exactly when the filter changed something.
    const bool unchanged = weights.distance == computeEdgeWeights(graph, raw, region).distance;
    EXPECT_EQ(weights.normals_filtered, !unchanged);
    return unchanged;
  };

  MeshArrays folded = testing::grid(40, 40);
  for (Eigen::Vector3f& p : folded.points)
    if (p.x() > 20) p.z() = p.x() - 20;
  EXPECT_TRUE(same(buildFaceGraph(folded), {}));

  MeshArrays noisy = testing::grid(40, 40);
  for (Eigen::Vector3f& p : noisy.points)
    p.z() = 0.3f * std::sin(12.9898f * p.x() + 78.233f * p.y());
  EXPECT_TRUE(same(buildFaceGraph(noisy), {}));

  // Heights rounded to steps of 0.5: plateaus joined by steps a face wide.
  MeshArrays terraced = testing::grid(40, 40);
  for (Eigen::Vector3f& p : terraced.points)
    p.z() = 0.5f * std::round(2.0f * std::sin(0.9f * p.x() + 0.4f * p.y()));
  const SurfaceGraph steps = buildFaceGraph(terraced);
  const EdgeWeights filtered = computeEdgeWeights(steps, defaults, {});
  const EdgeWeights unfiltered = computeEdgeWeights(steps, raw, {});
  EXPECT_LT(filtered.mean_angular, 0.5 * unfiltered.mean_angular);
  EXPECT_TRUE(filtered.normals_filtered);
  EXPECT_FALSE(unfiltered.normals_filtered);
  // 63 nodes: no pass at all.
  std::vector<std::uint8_t> small(steps.numNodes(), 0);
  for (int i = 0; i < 63; ++i) small[i] = 1;
  EXPECT_TRUE(same(steps, small));
}

}  // namespace
}  // namespace grabcut3d
