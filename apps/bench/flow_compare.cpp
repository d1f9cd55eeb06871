#include "flow_compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <pcl/segmentation/grabcut_segmentation.h>

#include "boost_flow.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/max_flow.h"
#include "measure.h"

namespace grabcut3d::bench {

FlowNetworkData firstIterationNetwork(const MeshArrays& mesh,
                                      const std::vector<Eigen::Vector3d>& centroids,
                                      const std::vector<BoxPrompt>& boxes,
                                      const Parameters& parameters) {
  const std::vector<std::uint8_t> inside = insideAllFrusta(centroids, boxes);
  const std::vector<std::int32_t> region = faceRegion(mesh, inside);
  const SurfaceGraph graph = buildFaceGraph(mesh, region);
  std::vector<std::uint8_t> foreground(region.size());
  for (std::size_t k = 0; k < region.size(); ++k) foreground[k] = inside[region[k]];
  const EdgeWeights weights = computeEdgeWeights(graph, parameters, foreground);
  const DataTerm data = computeDataTerm(graph, weights, foreground, parameters);

  return FlowNetwork(graph, weights, foreground, parameters.energy).arrays(data, foreground);
}

namespace {

template <typename Build, typename Solve, typename Side>
SolverRuns time(const std::string& name, int repeat, int nodes, Build&& build, Solve&& solve,
                Side&& side) {
  SolverRuns runs;
  runs.name = name;
  for (int r = 0; r < repeat; ++r) {
    Stopwatch watch;
    auto solver = build();
    runs.build_seconds.push_back(watch.lap());
    runs.flow = solve(*solver);
    runs.solve_seconds.push_back(watch.lap());
    if (r == 0) {
      runs.source_side = 0;
      for (int v = 0; v < nodes; ++v) runs.source_side += side(*solver, v) ? 1 : 0;
    }
    releaseFreeMemory();
  }
  return runs;
}

std::vector<std::uint8_t> sides(const FlowNetworkData& network, MaxFlow& flow) {
  std::vector<std::uint8_t> out(network.nodes);
  for (int v = 0; v < network.nodes; ++v) out[v] = flow.isSourceSide(v);
  return out;
}

}  // namespace

FlowComparison compareMaxFlow(const FlowNetworkData& network, int repeat, int slow_repeat) {
  FlowComparison comparison;
  comparison.nodes = network.nodes;
  comparison.edges = static_cast<std::int64_t>(network.tail.size());
  const std::size_t m = network.tail.size();
  std::vector<std::uint8_t> reference, labels;

  auto build_ours = [&](bool warm) {
    return [&network, m, warm]() {
      auto flow = std::make_unique<MaxFlow>(network.nodes);
      flow->reserveEdges(m);
      for (std::size_t e = 0; e < m; ++e)
        flow->addEdge(network.tail[e], network.head[e], network.capacity[e], network.capacity[e]);
      for (int v = 0; v < network.nodes; ++v)
        flow->setTerminalCapacities(v, network.source[v], network.sink[v]);
      if (warm) flow->setWarmStart(network.warm_order, network.warm_downhill);
      return flow;
    };
  };
  auto solve_ours = [](MaxFlow& flow) { return flow.solve(); };
  auto side_ours = [](MaxFlow& flow, int v) { return flow.isSourceSide(v); };

  // Ours first, to keep its labels as the reference.
  {
    auto flow = build_ours(false)();
    flow->solve();
    reference = sides(network, *flow);
  }
  const double reference_cut = cutCapacity(network, reference);
  comparison.solvers.push_back(
      time("ours", repeat, network.nodes, build_ours(false), solve_ours, side_ours));
  comparison.solvers.back().cut = reference_cut;
  comparison.solvers.push_back(
      time("ours_warm", repeat, network.nodes, build_ours(true), solve_ours, side_ours));
  {
    auto flow = build_ours(true)();
    flow->solve();
    labels = sides(network, *flow);
    for (int v = 0; v < network.nodes; ++v)
      comparison.solvers.back().differing_from_ours += labels[v] != reference[v];
    comparison.solvers.back().cut = cutCapacity(network, labels);
  }

  std::vector<std::uint8_t> boost_labels(network.nodes), pcl_labels(network.nodes);
  comparison.solvers.push_back(time(
      "boost_bk", slow_repeat, network.nodes,
      [&]() {
        auto graph = std::make_unique<BoostFlowGraph>(network.nodes);
        for (std::size_t e = 0; e < m; ++e)
          graph->addEdge(network.tail[e], network.head[e], network.capacity[e]);
        for (int v = 0; v < network.nodes; ++v)
          graph->setTerminals(v, network.source[v], network.sink[v]);
        return graph;
      },
      [](BoostFlowGraph& graph) { return graph.solve(); },
      [&](BoostFlowGraph& graph, int v) {
        boost_labels[v] = graph.sourceSide(v);
        return graph.sourceSide(v);
      }));
  for (int v = 0; v < network.nodes; ++v)
    comparison.solvers.back().differing_from_ours += boost_labels[v] != reference[v];
  comparison.solvers.back().cut = cutCapacity(network, boost_labels);

  using PclBK = pcl::segmentation::grabcut::BoykovKolmogorov;
  comparison.solvers.push_back(time(
      "pcl_bk", slow_repeat, network.nodes,
      [&]() {
        auto bk = std::make_unique<PclBK>(network.nodes);
        bk->addNodes(network.nodes);
        for (std::size_t e = 0; e < m; ++e)
          bk->addEdge(network.tail[e], network.head[e], network.capacity[e], network.capacity[e]);
        for (int v = 0; v < network.nodes; ++v) {
          bk->addSourceEdge(v, network.source[v]);
          bk->addTargetEdge(v, network.sink[v]);
        }
        return bk;
      },
      [](PclBK& bk) { return bk.solve(); },
      [&](PclBK& bk, int v) {
        pcl_labels[v] = bk.inSourceTree(v);
        return bk.inSourceTree(v);
      }));
  for (int v = 0; v < network.nodes; ++v)
    comparison.solvers.back().differing_from_ours += pcl_labels[v] != reference[v];
  comparison.solvers.back().cut = cutCapacity(network, pcl_labels);

  auto relative = [](double a, double b) {
    return std::abs(a - b) / std::max(std::max(std::abs(a), std::abs(b)), 1e-300);
  };
  const double reference_flow = comparison.solvers.front().flow;
  double worst_flow_to_cut = 0.0;
  for (const SolverRuns& runs : comparison.solvers) {
    comparison.max_relative_flow_difference =
        std::max(comparison.max_relative_flow_difference, relative(runs.flow, reference_flow));
    comparison.max_relative_cut_difference =
        std::max(comparison.max_relative_cut_difference, relative(runs.cut, reference_cut));
    worst_flow_to_cut = std::max(worst_flow_to_cut, relative(runs.flow, runs.cut));
  }
  if (!(comparison.max_relative_cut_difference <= 1e-9)) {
    throw std::runtime_error("max-flow: the solvers' cuts differ in capacity (relative " +
                             std::to_string(comparison.max_relative_cut_difference) +
                             "): one of them is not a minimum cut");
  }
  if (!(worst_flow_to_cut <= 1e-6)) {
    throw std::runtime_error("max-flow: a solver's flow value is " +
                             std::to_string(worst_flow_to_cut) +
                             " (relative) off the capacity of its own cut");
  }
  return comparison;
}

}  // namespace grabcut3d::bench
