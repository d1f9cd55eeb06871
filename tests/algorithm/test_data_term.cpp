// The data term: Dijkstra from B through F against a brute-force relaxation, and the
// normalised cost 1 - exp(-g / <g> / sigma_u).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "random_graphs.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Bellman-Ford over paths whose every node but the last lies in F.
std::vector<double> bruteForcePathDistance(const SurfaceGraph& graph, const EdgeWeights& weights,
                                           const std::vector<std::uint8_t>& foreground) {
  const int n = graph.numNodes();
  std::vector<double> g(n, kInfinity);
  for (int i = 0; i < n; ++i)
    if (!foreground[i]) g[i] = 0.0;
  for (int round = 0; round < n; ++round) {
    for (int i = 0; i < n; ++i) {
      if (!foreground[i]) continue;
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
        g[i] = std::min(g[i], weights.distance[k] + g[graph.neighbors[k]]);
    }
  }
  return g;
}

TEST(DataTerm, DijkstraMatchesBruteForceOnRandomGraphs) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 40;
    const SurfaceGraph graph = testing::randomGraph(n, 3.0, random);
    const std::vector<std::uint8_t> foreground = testing::randomMask(n, 0.7, random);
    Parameters parameters;
    const EdgeWeights weights = computeEdgeWeights(graph, parameters, foreground);
    const DataTerm term = computeDataTerm(graph, weights, foreground, parameters);
    const std::vector<double> expected = bruteForcePathDistance(graph, weights, foreground);
    double sum = 0;
    int finite = 0;
    for (int i = 0; i < n; ++i) {
      if (expected[i] == kInfinity) {
        EXPECT_EQ(term.path_distance[i], kInfinity) << "trial " << trial << " node " << i;
      } else {
        EXPECT_NEAR(term.path_distance[i], expected[i], 1e-9) << "trial " << trial << " node " << i;
      }
      if (foreground[i] && expected[i] < kInfinity) sum += expected[i], ++finite;
    }
    const double mean = finite ? sum / finite : 0.0;
    EXPECT_NEAR(term.mean_path_distance, mean, 1e-9);
    for (int i = 0; i < n; ++i) {
      if (!foreground[i]) {
        EXPECT_EQ(term.background_cost[i], 0.0);
      } else if (expected[i] == kInfinity) {
        EXPECT_EQ(term.background_cost[i], 1.0);
      } else if (mean > 0) {
        EXPECT_NEAR(term.background_cost[i],
                    1 - std::exp(-expected[i] / mean / parameters.energy.sigma_u), 1e-9);
      }
    }
  }
}

TEST(DataTerm, FacesFarFromTheBackgroundCostMore) {
  // A strip of 20 squares; the first column is B: the cost grows along the strip.
  const SurfaceGraph graph = buildFaceGraph(testing::grid(20, 1));
  std::vector<std::uint8_t> foreground(graph.numNodes(), 1);
  foreground[0] = foreground[1] = 0;
  Parameters parameters;
  const EdgeWeights weights = computeEdgeWeights(graph, parameters, foreground);
  const DataTerm term = computeDataTerm(graph, weights, foreground, parameters);
  for (std::int32_t f = 4; f < graph.numNodes(); f += 2) {
    EXPECT_GT(term.path_distance[f], term.path_distance[f - 2]);
    EXPECT_GT(term.background_cost[f], term.background_cost[f - 2]);
    EXPECT_LT(term.background_cost[f], 1.0);
  }
}

TEST(DataTerm, FilteredNormalsScaleSigmaU) {
  // The same strip and weights, once marked as coming from filtered normals: the cost is
  // 1 - exp(-G / (sigma_u * factor)) there, 1 - exp(-G / sigma_u) otherwise; g is the same.
  const SurfaceGraph graph = buildFaceGraph(testing::grid(20, 1));
  std::vector<std::uint8_t> foreground(graph.numNodes(), 1);
  foreground[0] = foreground[1] = 0;
  Parameters parameters;
  parameters.energy.filtered_sigma_u_factor = 3.0;
  EdgeWeights weights = computeEdgeWeights(graph, parameters, foreground);
  ASSERT_FALSE(weights.normals_filtered);  // a flat strip is not terraced
  const DataTerm raw = computeDataTerm(graph, weights, foreground, parameters);
  weights.normals_filtered = true;
  const DataTerm softer = computeDataTerm(graph, weights, foreground, parameters);
  ASSERT_GT(raw.mean_path_distance, 0.0);
  EXPECT_EQ(softer.path_distance, raw.path_distance);
  for (std::int32_t f = 2; f < graph.numNodes(); ++f) {
    const double G = raw.path_distance[f] / raw.mean_path_distance;
    EXPECT_NEAR(raw.background_cost[f], 1.0 - std::exp(-G / parameters.energy.sigma_u), 1e-12);
    EXPECT_NEAR(softer.background_cost[f], 1.0 - std::exp(-G / (3.0 * parameters.energy.sigma_u)),
                1e-12);
    EXPECT_LT(softer.background_cost[f], raw.background_cost[f]);
  }
}

TEST(DataTerm, ForegroundWithoutBackgroundAroundIsUnreachable) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(2, 2));
  const std::vector<std::uint8_t> everything(graph.numNodes(), 1);
  const EdgeWeights weights = computeEdgeWeights(graph, Parameters{}, everything);
  const DataTerm term = computeDataTerm(graph, weights, everything, Parameters{});
  for (std::int32_t f = 0; f < graph.numNodes(); ++f) {
    EXPECT_EQ(term.path_distance[f], kInfinity);
    EXPECT_EQ(term.background_cost[f], 1.0);
  }
}

}  // namespace
}  // namespace grabcut3d
