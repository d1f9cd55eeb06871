#include "grabcut3d/algorithm/flow_network.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grabcut3d {

FlowNetwork::FlowNetwork(const SurfaceGraph& graph, const EdgeWeights& weights,
                         const NodeMask& foreground, const Parameters::Energy& energy,
                         const Parameters::MaxFlowSolver& solver)
    : graph_(graph),
      weights_(weights),
      gamma_(energy.gamma),
      hard_background_(std::isinf(energy.hard_background_cost)),
      background_cost_(energy.hard_background_cost) {
  const std::int32_t n = graph.numNodes();
  flow_node_.assign(n, -1);
  for (std::int32_t i = 0; i < n; ++i) {
    if (!hard_background_ || foreground[i]) {
      flow_node_[i] = static_cast<std::int32_t>(graph_node_.size());
      graph_node_.push_back(i);
    }
  }
  // HPF's threshold first: where both are met, HPF is the faster (docs/benchmarks.md).
  solver_ = numFlowNodes() >= solver.hpf_from_nodes    ? Solver::kHpf
            : numFlowNodes() >= solver.ibfs_from_nodes ? Solver::kIbfs
                                                       : Solver::kBoykovKolmogorov;
  withSolver([&](auto& flow) { flow.reset(numFlowNodes()); });
  // Every refinement renormalises the whole data term, so the previous residual graph is a
  // poor start (measured: slower than a fresh, warm-started solve); the network is kept, the
  // flow restarts (IbfsMaxFlow and HpfMaxFlow always do).
  flow_.setReuse(false);
  boundary_capacity_.assign(graph_node_.size(), 0.0);
  std::size_t inner_links = 0;
  for (std::int32_t i : graph_node_) {
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      inner_links += flow_node_[graph.neighbors[k]] >= 0;
  }
  withSolver([&](auto& flow) {
    flow.reserveEdges(inner_links / 2);
    forEachLink([&](int u, int v, double capacity) {
      if (v < 0) {
        boundary_capacity_[u] += capacity;
      } else {
        flow.addEdge(u, v, capacity, capacity);
      }
    });
  });
}

// visit(u, v, capacity) for each link between flow nodes u and v (once, from its smaller graph
// node), and visit(u, -1, capacity) for each link from flow node u into fixed background.
template <typename Visit>
void FlowNetwork::forEachLink(Visit&& visit) const {
  for (std::int32_t i : graph_node_) {
    for (std::int64_t k = graph_.offsets[i]; k < graph_.offsets[i + 1]; ++k) {
      const std::int32_t j = graph_.neighbors[k];
      const double capacity = gamma_ * weights_.smoothness[k];
      if (flow_node_[j] < 0) {
        visit(flow_node_[i], -1, capacity);
      } else if (i < j) {
        visit(flow_node_[i], flow_node_[j], capacity);
      }
    }
  }
}

void FlowNetwork::terminalCapacities(std::size_t v, const DataTerm& data, const ColourTerm& colour,
                                     const NodeMask& foreground, const NodeConstraints& constraints,
                                     double& source, double& sink) const {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const std::int32_t i = graph_node_[v];
  const Constraint forced = constraints.empty() ? Constraint::Free : constraints[i];
  if (forced == Constraint::Object) {
    source = kInfinity, sink = boundary_capacity_[v];
  } else if (forced == Constraint::Background) {
    source = 0.0, sink = kInfinity;
  } else if (foreground[i]) {
    const double excess = colour.excess(i);
    const double object_cost = data.object_cost.empty() ? 0.0 : data.object_cost[i];
    source = data.background_cost[i] + std::max(excess, 0.0);
    sink = boundary_capacity_[v] + object_cost + std::max(-excess, 0.0);
  } else {
    source = 0.0, sink = background_cost_ + boundary_capacity_[v];
  }
}

void FlowNetwork::setCapacities(const DataTerm& data, const ColourTerm& colour,
                                const NodeMask& foreground, const NodeConstraints& constraints) {
  withSolver([&](auto& flow) {
    for (std::size_t v = 0; v < graph_node_.size(); ++v) {
      double source, sink;
      terminalCapacities(v, data, colour, foreground, constraints, source, sink);
      flow.setTerminalCapacities(static_cast<int>(v), source, sink);
    }
  });
}

void FlowNetwork::warmStart(const DataTerm& data, std::vector<int>& order,
                            std::vector<int>& downhill) const {
  order.clear();
  downhill.assign(graph_node_.size(), -1);
  order.reserve(data.settle_order.size());
  for (auto i = data.settle_order.rbegin(); i != data.settle_order.rend(); ++i) {
    const std::int32_t v = flow_node_[*i], toward = data.toward_background[*i];
    if (v < 0) continue;
    order.push_back(v);
    if (toward >= 0) downhill[v] = flow_node_[toward];
  }
}

void FlowNetwork::setWarmStart(const DataTerm& data) {
  std::vector<int> order, downhill;
  warmStart(data, order, downhill);
  withSolver([&](auto& flow) { flow.setWarmStart(std::move(order), std::move(downhill)); });
}

double FlowNetwork::solve() {
  return withSolver([](auto& flow) { return flow.solve(); });
}

void FlowNetwork::setCancelToken(const CancelToken& token) {
  withSolver([&](auto& flow) { flow.setCancelToken(token); });
}

NodeMask FlowNetwork::labels() const {
  NodeMask labels(flow_node_.size(), 0);
  withSolver([&](const auto& flow) {
    for (std::size_t v = 0; v < graph_node_.size(); ++v) {
      labels[graph_node_[v]] = flow.isSourceSide(static_cast<int>(v)) ? 1 : 0;
    }
  });
  return labels;
}

double cutCapacity(const FlowNetworkArrays& network, const std::vector<std::uint8_t>& source_side) {
  double cut = 0.0;
  for (int v = 0; v < network.nodes; ++v)
    cut += source_side[v] ? network.sink[v] : network.source[v];
  for (std::size_t e = 0; e < network.tail.size(); ++e) {
    if (source_side[network.tail[e]] != source_side[network.head[e]]) cut += network.capacity[e];
  }
  return cut;
}

FlowNetworkArrays FlowNetwork::arrays(const DataTerm& data, const NodeMask& foreground) const {
  FlowNetworkArrays arrays;
  arrays.nodes = numFlowNodes();
  forEachLink([&](int u, int v, double capacity) {
    if (v < 0) return;
    arrays.tail.push_back(u);
    arrays.head.push_back(v);
    arrays.capacity.push_back(capacity);
  });
  arrays.source.resize(arrays.nodes);
  arrays.sink.resize(arrays.nodes);
  for (int v = 0; v < arrays.nodes; ++v)
    terminalCapacities(v, data, ColourTerm(), foreground, {}, arrays.source[v], arrays.sink[v]);
  warmStart(data, arrays.warm_order, arrays.warm_downhill);
  return arrays;
}

}  // namespace grabcut3d
