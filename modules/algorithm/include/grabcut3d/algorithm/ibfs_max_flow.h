#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/large_page_allocator.h"

namespace grabcut3d {

/// Incremental breadth-first search (IBFS) max-flow on flat arrays, the alternative to the
/// Boykov–Kolmogorov solver (MaxFlow) for large networks. Same arguments, the same warm start and
/// the same min-cut convention as MaxFlow; solved from scratch on every solve().
///
/// Algorithm (Goldberg, Hed, Kaplan, Tarjan, Werneck, "Maximum flows by incremental
/// breadth-first search", ESA 2011, and the excesses of EIBFS, Goldberg, Hed, Kaplan, Kohli,
/// Tarjan, Werneck, ESA 2015; written from the papers, no code taken from any implementation):
/// the terminal capacities become one signed residual per node (source minus sink capacity),
/// and every push keeps an exact reparametrisation of the cut function. Before the search, after
/// the warm start, waves of pushes along exact distances to the deficits (a breadth-first search
/// backwards, then every node with excess, farthest first, pushes to neighbours one step closer;
/// Goldberg and Tarjan's pushes without their relabels) merge and move the spread supply of a
/// weak data term in bulk, while a wave absorbs at least 0.1 % of the excess left (73 waves on
/// the bench's 3.0M-node huge box, 1-2 on its tight and loose boxes). A source tree S (roots:
/// nodes with a positive residual) and a sink tree T (roots: negative residual) are kept as
/// breadth-first trees with distance labels: a tree arc joins a node of label d to its parent of
/// label d - 1. The trees grow one whole level at a time (a pass scans every node of the top
/// level D of one tree: the source tree when its top level is the smaller one, else the sink
/// tree). A residual arc from S to T found while scanning is augmented at once, by the
/// bottleneck of its arcs and of the sink root's deficit but not of the source root's excess:
/// where the supply is weak and spread over many nodes (a big box), one push moves what the path
/// carries, and the root, left with a deficit, becomes a sink root that its neighbours fill over
/// short paths (the excess idea of EIBFS). An orphan (its tree arc or terminal saturated) first
/// looks, from its current arc on, for a parent one label lower; else it is relabelled to one
/// more than its lowest-labelled residual neighbour in its tree (its children become orphans),
/// or made free when that label would lie beyond the top level + 1 (a node on the top level,
/// still to be scanned, will find it). Orphans settle in increasing label order. Source roots
/// turn into sink roots but never the reverse, so the search stops when the sink tree cannot
/// grow: T is then closed in the residual graph, and no path joins a positive residual to a
/// negative one.
///
/// Source-side convention (as MaxFlow): after solve(), isSourceSide(i) is true exactly for the
/// nodes reachable from the positive residuals in the residual graph (one breadth-first search
/// at the end). That is the smallest source side among all minimum cuts (the reparametrisation
/// changed every cut by the same constant), so in exact arithmetic the labels equal MaxFlow's,
/// node for node; with real capacities rounding may move tied nodes.
///
/// Infinity: as MaxFlow. Any capacity may be +infinity; a push is infinite only when every arc
/// and both roots are, and then (the hard constraints contradict each other) solve() returns
/// +infinity and the labelling is the minimal min cut of the graph with every infinite capacity
/// replaced by a finite M > 2 * (sum of finite capacities).
///
/// Determinism: no hashing, no pointers as keys, no randomness. Arcs are in CSR order (a stable
/// counting sort on the tail), levels are scanned in the order their nodes joined, orphans in
/// label order and first in, first out within a label; the same calls give bit-identical flows
/// and labels.
///
/// Re-solve: setTerminalCapacities() between solves is allowed; the next solve() starts from
/// scratch (no reuse of the residual graph; FlowNetwork does not reuse MaxFlow's either).
///
/// Complexity: O(n^2 m) for the labels' growth, plus O(n + m) per wave (at most 100); in
/// practice near-linear on the bench's box networks, but, like BK, far from it where the data
/// term is weak over millions of nodes: the labels creep up (2.5e8 relabels on the 3.0M-node
/// huge box after the waves, 1.1e9 without them; docs/benchmarks.md). Memory: 16 bytes per arc
/// (two per edge), 32 bytes per node plus up to five 4-byte node lists (frontiers, waves), and
/// 24 bytes per edge for the input copy.
class IbfsMaxFlow {
 public:
  using Capacity = double;

  IbfsMaxFlow() = default;
  explicit IbfsMaxFlow(int num_nodes);

  /// Clears edges, terminal capacities and results; node count becomes num_nodes (>= 0).
  void reset(int num_nodes);
  void reserveEdges(std::size_t num_edges);

  /// Adds arcs i→j with capacity cap_ij and j→i with cap_ji. i != j, both in range (throw
  /// std::invalid_argument otherwise; negative or NaN capacity also throws). Parallel edges add.
  void addEdge(int i, int j, Capacity cap_ij, Capacity cap_ji);

  /// Replaces node's terminal capacities (source→node, node→sink), before or between solves.
  /// Throws std::invalid_argument on a bad node or a negative/NaN capacity.
  void setTerminalCapacities(int node, Capacity from_source, Capacity to_sink);

  /// Computes the maximum flow of the current capacities and returns its value (+infinity if the
  /// hard constraints conflict, see above).
  Capacity solve();

  /// Result of the last solve(): true when the node is on the source side of the minimum cut.
  /// Throws std::logic_error before the first solve() and std::invalid_argument on a bad node.
  bool isSourceSide(int node) const;

  /// MaxFlow::setWarmStart's hint (same arguments, same checks): before the search, each node in
  /// `order` passes the source supply it holds on to `downhill[node]` as far as the arc allows,
  /// an exact reparametrisation (flow value and cut unchanged). An empty order clears it.
  void setWarmStart(std::vector<int> order, std::vector<int> downhill);

  /// MaxFlow::setCancelToken's cancellation: solve() polls the token in its waves and its
  /// search and throws Cancelled once it is set; the cut of a cancelled solve cannot be read,
  /// and the next solve() (from scratch, as always) is unaffected.
  void setCancelToken(CancelToken token) { cancel_poll_ = CancelPoll(std::move(token)); }

  int numNodes() const { return num_nodes_; }
  std::size_t numEdges() const { return edges_.size(); }  ///< undirected edges added
  /// Value returned by the last solve() (0 before).
  Capacity flow() const { return flow_; }

  /// Counters of the last solve(), for the bench.
  struct Statistics {
    std::int64_t waves = 0, passes = 0, augmentations = 0, path_arcs = 0, orphans = 0, relabels = 0,
                 freed = 0, sink_roots = 0;
  };
  const Statistics& statistics() const { return statistics_; }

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
    Capacity tr;    // residual terminal capacity: > 0 from the source, < 0 to the sink
    int first_arc;  // CSR offset; node num_nodes_ is a sentinel
    int parent;     // arc node→parent, or kTerminal / kOrphan / kNoParent
    int current;    // current arc: where the search for a parent of equal label resumes
    int label;      // distance to the tree's terminal (roots: 1)
    int scanned;    // number of the pass that last scanned the node
    std::uint8_t tree;
  };

  void checkNode(int node) const;
  void buildCsr();
  void applyWarmStart();
  void pushWaves();
  bool initFromScratch(Capacity infinity_substitute);
  Capacity finiteSubstituteForInfinity() const;
  bool run();
  bool augment(int arc);
  void processOrphans();
  void adopt(int p);
  void orphanChildren(int p);
  void makeOrphan(int p);
  void becomeSinkRoot(int p);
  void labelSourceSide();
  Capacity computeFlow() const;
  int maxLabel(std::uint8_t tree) const;

  int num_nodes_ = 0;
  detail::LargeArray<Edge> edges_;
  detail::LargeArray<Capacity> source_cap_;
  detail::LargeArray<Capacity> sink_cap_;

  detail::LargeArray<Node> nodes_;
  detail::LargeArray<Arc> arcs_;
  detail::LargeArray<Capacity> arc_cap_;        // original capacity of each CSR arc
  detail::LargeArray<Capacity> terminal_flow_;  // net flow source→node→sink routed, per node
  std::vector<int> frontier_[2];                // per tree: nodes of the top level, to scan
  std::vector<int> next_;                       // nodes joining the level above during a pass
  std::vector<int> orphans_[2];
  std::vector<std::vector<int>> orphan_buckets_;  // per label, while a tree's orphans settle
  int highest_bucket_ = -1;
  int processing_ = -1;  // tree whose orphans are being processed, or -1
  std::vector<std::uint8_t> source_side_;
  std::vector<int> warm_order_, warm_downhill_;
  std::vector<int> wave_distance_, wave_queue_;
  int top_[2] = {0, 0};  // per tree: the top level D
  int pass_tree_ = -1;   // tree being scanned, or -1 between passes
  int pass_ = 0;
  Statistics statistics_;
  CancelPoll cancel_poll_;

  bool csr_valid_ = false;
  bool solved_ = false;
  Capacity flow_ = 0;
};

}  // namespace grabcut3d
