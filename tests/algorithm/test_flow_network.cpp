// The s-t network of the cut: its arrays account for every link and the data term, its cut
// has the least energy of all labellings (brute force), its flow value equals the capacity of
// that cut, the warm start changes nothing but the path to it, and constrained nodes keep
// their label.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/flow_network.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "random_graphs.h"

namespace grabcut3d {
namespace {

struct RandomCase {
  SurfaceGraph graph;
  NodeMask foreground;
  Parameters parameters;
  EdgeWeights weights;
  DataTerm data;
};

RandomCase randomCase(int trial, std::mt19937& random) {
  RandomCase c;
  const int n = 3 + trial % 12;
  c.graph = testing::randomGraph(n, 3.0, random);
  c.foreground = testing::randomMask(n, 0.75, random);
  c.parameters.energy.gamma = 0.5 + trial % 4;
  c.weights = computeEdgeWeights(c.graph, c.parameters, c.foreground);
  c.data = computeDataTerm(c.graph, c.weights, c.foreground, c.parameters);
  return c;
}

// Two nodes and one edge, by hand: each side assignment pays its terminal arcs and, across the
// sides, the edge.
TEST(FlowNetwork, CutCapacityCountsTheArcsTheCutSevers) {
  FlowNetworkArrays arrays;
  arrays.nodes = 2;
  arrays.tail = {0}, arrays.head = {1}, arrays.capacity = {5.0};
  arrays.source = {1.0, 2.0}, arrays.sink = {3.0, 4.0};
  EXPECT_EQ(cutCapacity(arrays, {1, 1}), 3.0 + 4.0);
  EXPECT_EQ(cutCapacity(arrays, {0, 0}), 1.0 + 2.0);
  EXPECT_EQ(cutCapacity(arrays, {1, 0}), 3.0 + 2.0 + 5.0);
  EXPECT_EQ(cutCapacity(arrays, {0, 1}), 1.0 + 4.0 + 5.0);
}

TEST(FlowNetwork, ArraysHoldEveryLinkOfFAndTheDataTerm) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 40; ++trial) {
    const RandomCase c = randomCase(trial, random);
    const FlowNetwork network(c.graph, c.weights, c.foreground, c.parameters.energy);
    const FlowNetworkArrays arrays = network.arrays(c.data, c.foreground);
    // Hard background: one flow node per node of F, in node order.
    ASSERT_EQ(arrays.nodes, countSet(c.foreground));
    ASSERT_EQ(network.numFlowNodes(), arrays.nodes);
    std::vector<double> incident(arrays.nodes, 0.0);
    for (std::size_t e = 0; e < arrays.tail.size(); ++e) {
      EXPECT_NE(arrays.tail[e], arrays.head[e]);
      incident[arrays.tail[e]] += arrays.capacity[e];
      incident[arrays.head[e]] += arrays.capacity[e];
    }
    // Each node of F: its links to F are edges, its links to B are sink capacity; U(0) is the
    // source capacity.
    int v = 0;
    for (std::int32_t i = 0; i < c.graph.numNodes(); ++i) {
      if (!c.foreground[i]) continue;
      double links = 0.0;
      for (std::int64_t k = c.graph.offsets[i]; k < c.graph.offsets[i + 1]; ++k)
        links += c.parameters.energy.gamma * c.weights.smoothness[k];
      EXPECT_NEAR(incident[v] + arrays.sink[v], links, 1e-12 * (1 + links)) << "node " << i;
      EXPECT_EQ(arrays.source[v], c.data.background_cost[i]) << "node " << i;
      ++v;
    }
    EXPECT_EQ(arrays.warm_order.size(), c.data.settle_order.size());
  }
}

TEST(FlowNetwork, CutHasTheLeastEnergyAndTheFlowEqualsItsCapacity) {
  std::mt19937 random(12);
  for (int trial = 0; trial < 40; ++trial) {
    const RandomCase c = randomCase(trial, random);
    const double best =
        testing::bruteForceMinimumEnergy(c.graph, c.weights, c.data, c.foreground, c.parameters);
    NodeMask labels[2];
    for (int run = 0; run < 6; ++run) {  // BK, IBFS and HPF, each cold and warm
      const int warm = run % 2;
      Parameters::MaxFlowSolver solver;
      solver.ibfs_from_nodes = run < 2 ? 1 << 30 : 0;
      solver.hpf_from_nodes = run < 4 ? 1 << 30 : 0;
      FlowNetwork network(c.graph, c.weights, c.foreground, c.parameters.energy, solver);
      EXPECT_EQ(network.usesIbfs(), run == 2 || run == 3);
      EXPECT_EQ(network.usesHpf(), run >= 4);
      network.setCapacities(c.data, ColourTerm(), c.foreground, {});
      if (warm) network.setWarmStart(c.data);
      const double flow = network.solve();
      labels[warm] = network.labels();
      const double energy =
          segmentationEnergy(c.graph, c.weights, c.data, c.foreground, labels[warm], c.parameters);
      EXPECT_NEAR(energy, best, 1e-9 * (1 + best)) << "trial " << trial << " warm " << warm;
      // Max-flow min-cut: the flow value is the capacity of the cut found.
      NodeMask source_side;
      for (std::int32_t i = 0; i < c.graph.numNodes(); ++i)
        if (c.foreground[i]) source_side.push_back(labels[warm][i]);
      EXPECT_NEAR(flow, cutCapacity(network.arrays(c.data, c.foreground), source_side),
                  1e-9 * (1 + flow))
          << "trial " << trial;
      for (std::int32_t i = 0; i < c.graph.numNodes(); ++i)
        if (!c.foreground[i]) EXPECT_EQ(labels[warm][i], 0) << "B node " << i;
    }
  }
}

TEST(FlowNetwork, FiniteBackgroundCostPutsEveryNodeInTheNetwork) {
  std::mt19937 random(13);
  RandomCase c = randomCase(7, random);
  c.parameters.energy.hard_background_cost = 2.0;
  const FlowNetwork network(c.graph, c.weights, c.foreground, c.parameters.energy);
  EXPECT_EQ(network.numFlowNodes(), c.graph.numNodes());
  const FlowNetworkArrays arrays = network.arrays(c.data, c.foreground);
  for (std::int32_t i = 0; i < c.graph.numNodes(); ++i)
    if (!c.foreground[i]) EXPECT_EQ(arrays.sink[i], 2.0) << "B node " << i;
}

TEST(FlowNetwork, ConstrainedNodesKeepTheirLabel) {
  std::mt19937 random(14);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomCase c = randomCase(trial, random);
    NodeConstraints constraints(c.graph.numNodes(), Constraint::Free);
    std::vector<std::int32_t> in_f;
    for (std::int32_t i = 0; i < c.graph.numNodes(); ++i)
      if (c.foreground[i]) in_f.push_back(i);
    if (in_f.size() < 2) continue;
    const std::int32_t first = in_f.front(), second = in_f.back();
    constraints[first] = Constraint::Object;
    constraints[second] = Constraint::Background;
    FlowNetwork network(c.graph, c.weights, c.foreground, c.parameters.energy);
    network.setCapacities(c.data, ColourTerm(), c.foreground, constraints);
    network.solve();
    const NodeMask labels = network.labels();
    EXPECT_EQ(labels[first], 1) << "trial " << trial;
    EXPECT_EQ(labels[second], 0) << "trial " << trial;
  }
}

}  // namespace
}  // namespace grabcut3d
