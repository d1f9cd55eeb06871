#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/colour_term.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/hpf_max_flow.h"
#include "grabcut3d/algorithm/ibfs_max_flow.h"
#include "grabcut3d/algorithm/max_flow.h"
#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// A flow network as plain arrays, for handing it to other max-flow solvers (the bench).
///   nodes                     number of flow nodes
///   tail, head, capacity   e  an edge per link between flow nodes, the capacity both ways
///   source, sink           n  terminal capacities
///   warm_order, warm_downhill the warm start (MaxFlow::setWarmStart)
struct FlowNetworkArrays {
  int nodes = 0;
  std::vector<int> tail, head;
  std::vector<double> capacity;
  std::vector<double> source, sink;
  std::vector<int> warm_order, warm_downhill;
};

/// Capacity of the s-t cut that `source_side` (1 per flow node on the source side) gives: the
/// source arcs into the sink side, the sink arcs of the source side, and the links between the
/// sides, summed in one fixed order, so equal cuts give equal sums to the last bit.
double cutCapacity(const FlowNetworkArrays& network, const std::vector<std::uint8_t>& source_side);

/// The s-t network of the cut: source = object, sink = rest. With hard background (K = inf)
/// only the foreground it is built for takes part; the links from it to B become sink capacity,
/// since B is fixed to 0. Nodes that later leave F stay in the network, pinned to the sink.
/// Built once per segmentation: only the terminal capacities change between iterations.
/// The graph and weights must outlive the network. `solver` picks MaxFlow, IbfsMaxFlow or
/// HpfMaxFlow by the network's node count (Parameters::MaxFlowSolver); all give the same minimum
/// cut.
class FlowNetwork {
 public:
  FlowNetwork(const SurfaceGraph& graph, const EdgeWeights& weights, const NodeMask& foreground,
              const Parameters::Energy& energy, const Parameters::MaxFlowSolver& solver = {});

  /// Terminal capacities for the data term of `foreground`: cutting source->f pays U(0) of F's
  /// nodes, cutting f->sink pays the label 1 (K on B, the links into fixed background on F).
  /// The colour term's two costs enter as their difference on one side (the same cut, less
  /// flow). Constrained nodes are tied to their terminal by an infinite capacity.
  void setCapacities(const DataTerm& data, const ColourTerm& colour, const NodeMask& foreground,
                     const NodeConstraints& constraints);

  /// Routes the source supply along the data term's shortest paths towards B before the first
  /// search: that is where the flow has to go, and it spares the solver long augmenting paths.
  void setWarmStart(const DataTerm& data);

  /// The minimum cut's flow value.
  double solve();
  /// solve() throws Cancelled once the token is set (MaxFlow::setCancelToken).
  void setCancelToken(const CancelToken& token);

  /// Per graph node: 1 on the source side of the last solve.
  NodeMask labels() const;

  int numFlowNodes() const { return static_cast<int>(graph_node_.size()); }
  /// True when the network is cut by IbfsMaxFlow.
  bool usesIbfs() const { return solver_ == Solver::kIbfs; }
  /// True when the network is cut by HpfMaxFlow.
  bool usesHpf() const { return solver_ == Solver::kHpf; }

  /// The network with the capacities of `data` (no colour, no constraints) and its warm start,
  /// as arrays: exactly what setCapacities and setWarmStart give this network's solver.
  FlowNetworkArrays arrays(const DataTerm& data, const NodeMask& foreground) const;

 private:
  template <typename Visit>
  void forEachLink(Visit&& visit) const;
  // f(solver) with the solver in use; all have MaxFlow's interface.
  template <typename F>
  decltype(auto) withSolver(F&& f) {
    if (solver_ == Solver::kHpf) return f(hpf_);
    return solver_ == Solver::kIbfs ? f(ibfs_) : f(flow_);
  }
  template <typename F>
  decltype(auto) withSolver(F&& f) const {
    if (solver_ == Solver::kHpf) return f(hpf_);
    return solver_ == Solver::kIbfs ? f(ibfs_) : f(flow_);
  }
  void terminalCapacities(std::size_t v, const DataTerm& data, const ColourTerm& colour,
                          const NodeMask& foreground, const NodeConstraints& constraints,
                          double& source, double& sink) const;
  void warmStart(const DataTerm& data, std::vector<int>& order, std::vector<int>& downhill) const;

  const SurfaceGraph& graph_;
  const EdgeWeights& weights_;
  double gamma_;
  bool hard_background_;
  double background_cost_;
  std::vector<std::int32_t> flow_node_;   // per graph node, -1 when fixed to background
  std::vector<std::int32_t> graph_node_;  // per flow node
  std::vector<double> boundary_capacity_;
  enum class Solver { kBoykovKolmogorov, kIbfs, kHpf };
  Solver solver_ = Solver::kBoykovKolmogorov;
  MaxFlow flow_;      // when kBoykovKolmogorov
  IbfsMaxFlow ibfs_;  // when kIbfs
  HpfMaxFlow hpf_;    // when kHpf
};

}  // namespace grabcut3d
