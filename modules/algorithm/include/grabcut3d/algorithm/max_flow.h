#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/large_page_allocator.h"

namespace grabcut3d {

/// Boykov–Kolmogorov max-flow on flat arrays. Node i's terminal capacities:
/// source→i and i→sink. After solve(), a node in the source set (reachable from the source in the
/// residual graph) is the "source side" of the min cut.
///
/// Algorithm: two search trees (S rooted at the source, T rooted at the sink) are grown alternately
/// from a FIFO of active nodes; when they touch, the path is augmented, saturated tree arcs turn
/// their children into orphans, and the orphans are re-attached (adopted) or freed. Distances to
/// the terminals, stamped with the augmentation counter, steer adoption towards short origins
/// (Boykov & Kolmogorov, PAMI 2004, incl. their implementation notes).
///
/// Source-side convention: isSourceSide(i) is true exactly for the nodes reachable from the source
/// in the residual graph of the final flow. Every other node, including nodes reachable by neither
/// tree (free nodes) and isolated nodes, is on the sink side. This set is the smallest source side
/// among all minimum cuts, so it does not depend on which maximum flow was found: in exact
/// arithmetic (e.g. integer capacities) the labelling is a function of the capacities alone, even
/// across re-solves. With real capacities, rounding may leave a tiny residual where exact
/// arithmetic would saturate, which can move tied nodes.
///
/// Determinism: no hashing, no pointers as keys, no randomness. Arcs are laid out in CSR order by
/// a stable counting sort on the tail (insertion order within a node), and the active/orphan
/// queues are FIFO; the same sequence of calls yields bit-identical flow and labels.
///
/// Infinity: any capacity may be +infinity (hard constraint). Bottlenecks are taken as minima, so
/// a path is infinite only if every arc on it, both terminal arcs included, is infinite; residual
/// updates never compute inf - inf. If such a path exists (the hard constraints contradict each
/// other, e.g. a node with both terminal capacities infinite), solve() returns +infinity and the
/// labelling is the minimal min cut of the graph where every infinite capacity is replaced by a
/// finite M > 2 * (sum of finite capacities): it violates the fewest hard constraints and, among
/// those labellings, has the least finite cost (up to rounding at the scale of M).
///
/// Re-solve: after a finite solve(), setTerminalCapacities() re-parametrises the node's residual
/// terminal capacity from the flow already through it (Kohli & Torr, dynamic graph cuts), and the
/// next solve() repairs only the affected parts of the search trees before continuing. Adding an
/// edge, reset(), an infinite result or setReuse(false) fall back to solving from scratch.
///
/// Complexity: O(m n^2 |C|) worst case for integer capacities (no polynomial bound for reals),
/// near-linear in practice on sparse mesh/grid graphs. Memory: 16 bytes per arc (two per edge),
/// plus ~64 bytes per node and 24 bytes per edge for the input copy.
class MaxFlow {
 public:
  using Capacity = double;

  MaxFlow() = default;
  explicit MaxFlow(int num_nodes);

  /// Clears edges, terminal capacities and results; node count becomes num_nodes (>= 0).
  void reset(int num_nodes);
  void reserveEdges(std::size_t num_edges);

  /// Adds arcs i→j with capacity cap_ij and j→i with cap_ji. i != j, both in range (throw
  /// std::invalid_argument otherwise; negative or NaN capacity also throws). Parallel edges are
  /// allowed and simply add up.
  void addEdge(int i, int j, Capacity cap_ij, Capacity cap_ji);

  /// Replaces node's terminal capacities (source→node, node→sink). May be called before or between
  /// solves. Throws std::invalid_argument on a bad node or a negative/NaN capacity.
  void setTerminalCapacities(int node, Capacity from_source, Capacity to_sink);

  /// Computes the maximum flow of the current capacities and returns its value (+infinity if the
  /// hard constraints conflict, see above).
  Capacity solve();

  /// Result of the last solve(): true when the node is on the source side of the minimum cut.
  /// Throws std::logic_error before the first solve() and std::invalid_argument on a bad node.
  bool isSourceSide(int node) const;

  int numNodes() const { return num_nodes_; }
  std::size_t numEdges() const { return edges_.size(); }  ///< undirected edges added

  /// Value returned by the last solve() (0 before).
  Capacity flow() const { return flow_; }
  /// A hint for solves that start from scratch: before the search, each node in `order` passes
  /// the source supply it holds on to `downhill[node]` (a neighbour; -1: keep it), as far as the
  /// arc between them allows. Every push is an exact reparametrisation of the energy, so the flow
  /// value and the cut are unchanged; only the work is. It pays where supply must travel far to
  /// reach the sink: pass a shortest-path forest towards the sink-connected nodes, each node
  /// before the node it pushes to. An empty order clears the hint.
  void setWarmStart(std::vector<int> order, std::vector<int> downhill);

  /// Cooperative cancellation: solve() polls the token every few thousand steps of its search
  /// and throws Cancelled once it is set. A cancelled solve leaves no cut to read (isSourceSide
  /// throws) and nothing to reuse: the next solve() starts from scratch and gives the cut an
  /// uncancelled solve of the same capacities gives.
  void setCancelToken(CancelToken token) { cancel_poll_ = CancelPoll(std::move(token)); }

  /// Enables (default) or disables reusing the residual graph and trees between solves.
  void setReuse(bool enabled) { reuse_ = enabled; }
  /// True if the last solve() continued from the previous residual graph instead of restarting.
  bool lastSolveReused() const { return last_solve_reused_; }

 private:
  struct Edge {
    int i;
    int j;
    Capacity cap_ij;
    Capacity cap_ji;
  };
  struct Arc {
    int head;       // node the arc points to
    int rev;        // index of the opposite arc head→tail
    Capacity rcap;  // residual capacity
  };
  struct Node {
    Capacity tr;      // residual terminal capacity: > 0 from the source, < 0 to the sink
    std::int64_t ts;  // time_ at which dist was last known to be exact
    int first_arc;    // CSR offset; node num_nodes_ is a sentinel
    int parent;       // arc node→parent, or kTerminal / kOrphan / kNoParent
    int next_active;  // intrusive FIFO link, kNotQueued if not queued
    int dist;         // heuristic number of arcs to the tree's terminal
    std::uint8_t tree;
  };

  void checkNode(int node) const;
  void applyWarmStart();
  void buildCsr();
  bool initFromScratch(Capacity infinity_substitute);
  Capacity finiteSubstituteForInfinity() const;
  void applyTerminalChanges();
  bool run();
  int grow(int p);
  bool augment(int arc);
  void processOrphans();
  void adopt(int p);
  int originDistance(int q);
  void freeNode(int p);
  void makeRoot(int p, std::uint8_t tree);
  void makeOrphan(int p);
  void activate(int p);
  Capacity computeFlow() const;
  Capacity treeArcResidual(std::uint8_t tree, int child_arc) const;

  int num_nodes_ = 0;
  detail::LargeArray<Edge> edges_;
  detail::LargeArray<Capacity> source_cap_;
  detail::LargeArray<Capacity> sink_cap_;

  detail::LargeArray<Node> nodes_;
  detail::LargeArray<Arc> arcs_;
  detail::LargeArray<Capacity> arc_cap_;  // original capacity of each CSR arc
  detail::LargeArray<Capacity>
      terminal_flow_;         // net flow source→node→sink already routed, per node
  std::vector<int> changed_;  // nodes whose terminal capacities changed since solve
  std::vector<std::uint8_t> is_changed_;
  std::vector<int> orphans_;
  std::vector<int> warm_order_, warm_downhill_;
  int active_head_ = -1;
  int active_tail_ = -1;
  std::int64_t time_ = 0;
  CancelPoll cancel_poll_;

  bool csr_valid_ = false;    // arcs_/nodes_ match edges_
  bool state_valid_ = false;  // residual graph and trees are a finished solve of current caps
  bool solved_ = false;
  bool reuse_ = true;
  bool last_solve_reused_ = false;
  Capacity flow_ = 0;
};

}  // namespace grabcut3d
