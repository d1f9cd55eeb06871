// The bilateral normal filter: noise on a plane is filtered out, a crease is kept, zero normals
// stay zero, and only the region and its ring take part.

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/normal_filter.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// The largest angle (radians) between a normal of `nodes` and `direction`.
double worstAngle(const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& nodes,
                  const Eigen::Vector3d& direction) {
  double worst = 0.0;
  for (int i : nodes)
    worst = std::max(worst, std::acos(std::clamp(normals[i].dot(direction), -1.0, 1.0)));
  return worst;
}

std::vector<int> allNodes(const SurfaceGraph& graph) {
  std::vector<int> nodes(graph.numNodes());
  for (int i = 0; i < graph.numNodes(); ++i) nodes[i] = i;
  return nodes;
}

// A side x side grid with its inner vertices moved up and down by a fixed pattern of amplitude
// `amplitude`: depth noise on a flat table.
MeshArrays noisyGrid(float amplitude, int side = 20) {
  MeshArrays mesh = testing::grid(side, side);
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const float x = mesh.points[v].x(), y = mesh.points[v].y();
    if (x > 0 && x < side && y > 0 && y < side)
      mesh.points[v].z() = amplitude * std::sin(12.9898f * x + 78.233f * y);
  }
  return mesh;
}

TEST(NormalFilter, NoiseOnAPlaneIsFilteredOut) {
  const SurfaceGraph graph = buildFaceGraph(noisyGrid(0.15f));
  const std::vector<int> nodes = allNodes(graph);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double before = worstAngle(graph.normals, nodes, up);
  ASSERT_GT(before, 0.2);  // the noise tilts faces by more than 11 degrees
  const std::vector<Eigen::Vector3d> filtered = filteredNormals(graph, 16, 0.35);
  EXPECT_LT(worstAngle(filtered, nodes, up), before / 3.0);
  for (const Eigen::Vector3d& n : filtered) EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  // No passes: the graph's own normals.
  EXPECT_EQ(filteredNormals(graph, 0, 0.35), graph.normals);
}

TEST(NormalFilter, ACreaseIsKept) {
  // The grid folded up by 60 degrees along x = 10: the two sides' normals are 1 apart
  // (|n_i - n_j|), far beyond sigma.
  MeshArrays mesh = testing::grid(20, 6);
  const float c = 0.5f, s = std::sqrt(3.0f) / 2.0f;
  for (Eigen::Vector3f& p : mesh.points) {
    if (p.x() <= 10) continue;
    const float run = p.x() - 10;
    p.x() = 10 + c * run, p.z() = s * run;
  }
  const SurfaceGraph graph = buildFaceGraph(mesh);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), folded_normal(-s, 0, c);
  // Few passes keep it sharp; many round it off over a few links on either side (the kernel
  // never quite vanishes: 64 passes turn the faces next to the fold by 0.5 and 0.18 rad), but
  // the turn stays where the fold is and the sides away from it keep their normals.
  for (int passes : {8, 64}) {
    const std::vector<Eigen::Vector3d> filtered = filteredNormals(graph, passes, 0.35);
    std::vector<int> flat, folded;
    for (int i = 0; i < graph.numNodes(); ++i) {
      if (graph.positions[i].x() < (passes == 8 ? 9.0 : 6.0)) flat.push_back(i);
      if (graph.positions[i].x() > 10.0 + c * (passes == 8 ? 1.0 : 3.0)) folded.push_back(i);
    }
    EXPECT_LT(worstAngle(filtered, flat, up), 0.05) << passes << " passes";
    EXPECT_LT(worstAngle(filtered, folded, folded_normal), 0.05) << passes << " passes";
    // The largest turn between linked faces is the one across the fold.
    double largest = 0.0, across_the_fold = 0.0;
    for (int i = 0; i < graph.numNodes(); ++i)
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const int j = graph.neighbors[k];
        const double turn = std::acos(std::clamp(filtered[i].dot(filtered[j]), -1.0, 1.0));
        largest = std::max(largest, turn);
        if (graph.positions[i].x() < 10.0 && graph.positions[j].x() > 10.0)
          across_the_fold = std::max(across_the_fold, turn);
      }
    EXPECT_DOUBLE_EQ(across_the_fold, largest) << passes << " passes";
    EXPECT_GT(across_the_fold, passes == 8 ? 0.9 : 0.3) << passes << " passes";
  }
}

// The filter as its header states it, one exp per link end: the reference the implementation
// (one exp per undirected link) must match bit for bit.
std::vector<Eigen::Vector3d> directSum(const SurfaceGraph& graph, int iterations, double sigma,
                                       const std::vector<std::uint8_t>& region) {
  const int n = graph.numNodes();
  std::vector<std::uint8_t> taken(n, region.empty() ? 1 : 0);
  for (int i = 0; !region.empty() && i < n; ++i) {
    if (!region[i]) continue;
    taken[i] = 1;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      taken[graph.neighbors[k]] = 1;
  }
  std::vector<Eigen::Vector3d> normals = graph.normals, next = graph.normals;
  const double scale = -0.5 / (sigma * sigma);
  for (int pass = 0; pass < iterations; ++pass) {
    for (int i = 0; i < n; ++i) {
      if (!taken[i]) continue;
      const Eigen::Vector3d& own = normals[i];
      if (own.isZero()) {
        next[i] = own;
        continue;
      }
      Eigen::Vector3d sum = graph.areas[i] * own;
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const Eigen::Vector3d& other = normals[graph.neighbors[k]];
        if (!taken[graph.neighbors[k]] || other.isZero()) continue;
        sum +=
            graph.areas[graph.neighbors[k]] * std::exp(scale * (own - other).squaredNorm()) * other;
      }
      const double length = sum.norm();
      next[i] = length > 0.0 && std::isfinite(length) ? Eigen::Vector3d(sum / length) : own;
    }
    normals.swap(next);
  }
  return normals;
}

TEST(NormalFilter, EqualsTheDirectSumBitForBit) {
  SurfaceGraph graph = buildFaceGraph(noisyGrid(0.3f));
  graph.normals[17] = graph.normals[230] = Eigen::Vector3d::Zero();
  std::vector<std::uint8_t> region(graph.numNodes(), 0);
  for (int i = 0; i < graph.numNodes(); ++i)
    region[i] = graph.positions[i].x() > 3.0 && graph.positions[i].y() < 12.0;
  for (const auto& mask : {std::vector<std::uint8_t>(), region}) {
    for (const int iterations : {1, 7, 64}) {
      const auto filtered = filteredNormals(graph, iterations, 0.35, mask);
      const auto reference = directSum(graph, iterations, 0.35, mask);
      ASSERT_EQ(filtered.size(), reference.size());
      for (std::size_t i = 0; i < filtered.size(); ++i)
        ASSERT_EQ(filtered[i], reference[i]) << "node " << i << ", " << iterations << " passes";
    }
  }
}

// Enough nodes for the two threads: each half-pass's split must not change a bit.
TEST(NormalFilter, TwoThreadsGiveTheDirectSumBitForBit) {
  if (std::thread::hardware_concurrency() < 2)
    GTEST_SKIP() << "one core here: the filter runs on one thread, as the test above checks";
  SurfaceGraph graph = buildFaceGraph(noisyGrid(0.3f, 110));
  ASSERT_GE(std::size_t(graph.numNodes()), kParallelNormalFilterNodes);
  graph.normals[17] = graph.normals[12000] = Eigen::Vector3d::Zero();
  for (const int iterations : {1, 2, 9}) {
    const auto filtered = filteredNormals(graph, iterations, 0.35, {});
    const auto reference = directSum(graph, iterations, 0.35, {});
    for (std::size_t i = 0; i < filtered.size(); ++i)
      ASSERT_EQ(filtered[i], reference[i]) << "node " << i << ", " << iterations << " passes";
  }
}

TEST(NormalFilter, ZeroNormalsStayAndOnlyTheRegionAndItsRingTakePart) {
  SurfaceGraph graph = buildFaceGraph(noisyGrid(0.15f));
  graph.normals[5] = Eigen::Vector3d::Zero();
  std::vector<std::uint8_t> region(graph.numNodes(), 0);
  for (int i = 0; i < graph.numNodes(); ++i) region[i] = graph.positions[i].x() < 8.0;
  const std::vector<Eigen::Vector3d> filtered = filteredNormals(graph, 8, 0.35, region);
  EXPECT_TRUE(filtered[5].isZero());
  int changed_inside = 0;
  for (int i = 0; i < graph.numNodes(); ++i) {
    bool ring = region[i];
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      ring = ring || region[graph.neighbors[k]];
    if (!ring) EXPECT_EQ(filtered[i], graph.normals[i]) << "node " << i << " is beyond the ring";
    if (region[i] && filtered[i] != graph.normals[i]) ++changed_inside;
  }
  EXPECT_GT(changed_inside, 0);
  // The region's result does not depend on what lies beyond its ring: the subgraph of region
  // and ring alone (as box_region.h builds it) gives the same normals.
  SurfaceGraph moved = graph;
  for (int i = 0; i < moved.numNodes(); ++i)
    if (moved.positions[i].x() > 10.0) moved.normals[i] = Eigen::Vector3d::UnitX();
  const std::vector<Eigen::Vector3d> again = filteredNormals(moved, 8, 0.35, region);
  for (int i = 0; i < graph.numNodes(); ++i)
    if (region[i]) EXPECT_EQ(again[i], filtered[i]) << "node " << i;
}

TEST(NormalFilter, BadArgumentsAreNamed) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(2, 2));
  EXPECT_THROW(filteredNormals(graph, -1, 0.35), Error);
  EXPECT_THROW(filteredNormals(graph, 1, 0.0), Error);
  EXPECT_THROW(filteredNormals(graph, 1, 0.35, std::vector<std::uint8_t>(3, 1)), Error);
}

}  // namespace
}  // namespace grabcut3d
