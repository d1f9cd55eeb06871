#pragma once

// What the three max-flow solvers (MaxFlow, IbfsMaxFlow, HpfMaxFlow) check of their input the
// same way, and the one finite stand-in for infinity they share. `solver` names the caller in
// the messages ("MaxFlow", ...). Private to the algorithm module.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace grabcut3d::max_flow_checks {

/// Throws std::invalid_argument "SOLVER: node out of range" unless 0 <= node < num_nodes.
void checkNode(const char* solver, int node, int num_nodes);

/// The checks of addEdge(i, j, cap_ij, cap_ji) with `num_edges` edges added so far: both nodes
/// in range, no self loop, no negative or NaN capacity, fewer than INT_MAX / 2 edges.
void checkEdge(const char* solver, int i, int j, double cap_ij, double cap_ji, int num_nodes,
               std::size_t num_edges);

/// The checks of setTerminalCapacities(node, from_source, to_sink).
void checkTerminals(const char* solver, int node, double from_source, double to_sink,
                    int num_nodes);

/// The checks of setWarmStart(order, downhill): every node of `order` in range, `downhill` one
/// entry per node (when `order` is not empty), each -1 or a node.
void checkWarmStart(const char* solver, const std::vector<int>& order,
                    const std::vector<int>& downhill, int num_nodes);

/// The finite M that replaces +infinity when the hard constraints conflict: any cut's finite
/// part is <= sum < M / 2, so with M per infinite term the minimum cut first minimises the
/// number of infinite terms, then the finite cost; M is capped so that every flow and residual
/// stays finite.
/// `Capacities`: any range of doubles (the solvers' LargeArray).
template <typename SourceCaps, typename SinkCaps, typename ArcCaps>
double finiteSubstituteForInfinity(const SourceCaps& source_cap, const SinkCaps& sink_cap,
                                   const ArcCaps& arc_cap) {
  double sum = 0;
  double num_infinite = 0;
  auto add = [&](double c) {
    if (std::isinf(c)) {
      num_infinite += 1;
    } else {
      sum += c;
    }
  };
  for (double c : source_cap) add(c);
  for (double c : sink_cap) add(c);
  for (double c : arc_cap) add(c);
  const double limit = std::numeric_limits<double>::max() / (4 * (num_infinite + 1));
  const double m = 2 * sum + 1;
  return m <= limit ? m : limit;
}

}  // namespace grabcut3d::max_flow_checks
