#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/large_page_allocator.h"

namespace grabcut3d {

/// Hochbaum's pseudoflow (HPF) minimum cut on flat arrays, the third solver beside MaxFlow (BK)
/// and IbfsMaxFlow. Same arguments, the same warm start and the same min-cut convention as
/// MaxFlow; solved from scratch on every solve().
///
/// Algorithm (Hochbaum, "The pseudoflow algorithm: a new algorithm for the maximum-flow
/// problem", Operations Research 2008; Chandran, Hochbaum, "A computational study of the
/// pseudoflow and push-relabel algorithms", Operations Research 2009; written from the papers, no
/// code taken from any implementation): phase 1 of the lowest-label variant. Every terminal arc
/// starts saturated, so each node holds an excess (source minus sink capacity, after the warm
/// start's pushes). The nodes form a forest of normalized trees: only a root holds a non-zero
/// excess; a tree is strong when its root's excess is positive, else weak. Labels are valid
/// (l(u) <= l(v) + 1 for every residual arc u→v) and monotone (a child's label is at least its
/// parent's), so the lowest-labelled strong root has the lowest label of all strong nodes and
/// every node one label below it is weak. Strong roots wait in first-in-first-out buckets, one
/// per label. The lowest one is processed: a depth-first walk over the nodes of its tree with the
/// root's label l looks, from each node's current arc on, for a merger arc, a residual arc to a
/// node labelled l - 1. Found: the strong tree is re-rooted at the arc's tail and hung below its
/// head, and the old root's excess is pushed along the tree path to the weak root; an arc that
/// cannot take all of it is saturated and split, its tail becoming a strong root with the rest.
/// Not found: each walked node is relabelled to l + 1 after its children with label l, and the
/// root goes to bucket l + 1. Phase 1 ends when no strong root is left below the top label: the
/// strong nodes then have no residual arc to a weak one. Before phase 1, up to 8 of IbfsMaxFlow's
/// waves of pushes down exact distances to the deficits move the spread excess of a weak data
/// term in bulk. The labels start as exact distances to the deficits (a breadth-first search
/// backwards through residual arcs; nodes that reach none get the top label and are never
/// processed), and that global relabel is repeated once the work since the last one exceeds
/// twice the network's size (tree arcs that break monotony are split then, their tails becoming
/// roots without excess). A label left empty by a relabel is a gap, and in the lowest-label
/// order every strong node is then above it, cut off from the deficits: phase 1 ends there. No
/// phase 2: the cut needs no flow.
///
/// Source-side convention (as MaxFlow): after solve(), isSourceSide(i) is true exactly for the
/// nodes reachable from a positive excess in the residual graph (one breadth-first search at the
/// end). No path joins a positive excess to a negative one, so that is the smallest source side
/// among all minimum cuts; in exact arithmetic the labels equal MaxFlow's, node for node.
///
/// Value: solve() returns the capacity of that cut, summed from the capacities given (the others
/// return the flow they routed; both are the max-flow value, equal to rounding).
///
/// Infinity: as MaxFlow. Any capacity may be +infinity. A push that would move an infinite
/// excess over an infinite arc (or a node whose both terminal arcs are infinite) restarts the
/// solve with every infinite capacity replaced by a finite M > 2 * (sum of finite capacities);
/// the minimum cuts are the same unless the hard constraints contradict each other, and then
/// solve() returns +infinity and the labelling is the minimal min cut of the graph with M.
///
/// Determinism: no hashing, no pointers as keys, no randomness. Arcs are in CSR order (a stable
/// counting sort on the tail), buckets are first in, first out, global relabels visit nodes in
/// index order; the same calls give bit-identical cuts, values and labels.
///
/// Complexity: O(n^2 m) for the lowest-label variant as written (simple trees; Hochbaum's
/// O(m n log n) needs dynamic trees), plus O(n + m) per wave and per global relabel, at most one
/// per O(n + m) work. Memory: 24 bytes per arc (two per edge: head, opposite arc, residual and
/// the opposite's residual) and 8 more for its original capacity, 52 bytes per node (44 in the
/// node, 4 for its label, 4 for its distance in the waves), 12 per label for the buckets and the
/// label counts (n + 2 labels), up to 4 for a queue, and 24 bytes per edge for the input copy.
class HpfMaxFlow {
 public:
  using Capacity = double;

  HpfMaxFlow() = default;
  explicit HpfMaxFlow(int num_nodes);

  /// Clears edges, terminal capacities and results; node count becomes num_nodes (>= 0).
  void reset(int num_nodes);
  void reserveEdges(std::size_t num_edges);

  /// Adds arcs i→j with capacity cap_ij and j→i with cap_ji. i != j, both in range (throw
  /// std::invalid_argument otherwise; negative or NaN capacity also throws). Parallel edges add.
  void addEdge(int i, int j, Capacity cap_ij, Capacity cap_ji);

  /// Replaces node's terminal capacities (source→node, node→sink), before or between solves.
  /// Throws std::invalid_argument on a bad node or a negative/NaN capacity.
  void setTerminalCapacities(int node, Capacity from_source, Capacity to_sink);

  /// Computes the minimum cut of the current capacities and returns its capacity, the maximum
  /// flow's value (+infinity if the hard constraints conflict, see above).
  Capacity solve();

  /// Result of the last solve(): true when the node is on the source side of the minimum cut.
  /// Throws std::logic_error before the first solve() and std::invalid_argument on a bad node.
  bool isSourceSide(int node) const;

  /// MaxFlow::setWarmStart's hint (same arguments, same checks): before phase 1, each node in
  /// `order` passes the excess it holds on to `downhill[node]` as far as the arc allows, an
  /// exact reparametrisation (cut capacities unchanged). An empty order clears it.
  void setWarmStart(std::vector<int> order, std::vector<int> downhill);

  /// MaxFlow::setCancelToken's cancellation: solve() polls the token in its relabels and its
  /// processing of roots and throws Cancelled once it is set; the cut of a cancelled solve cannot
  /// be read, and the next solve() (from scratch, as always) is unaffected.
  void setCancelToken(CancelToken token) { cancel_poll_ = CancelPoll(std::move(token)); }

  int numNodes() const { return num_nodes_; }
  std::size_t numEdges() const { return edges_.size(); }  ///< undirected edges added
  /// Value returned by the last solve() (0 before).
  Capacity flow() const { return flow_; }

  /// Counters of the last solve(), for the bench.
  struct Statistics {
    std::int64_t waves = 0, global_relabels = 0, roots_processed = 0, mergers = 0, push_arcs = 0,
                 splits = 0, relabels = 0, arc_scans = 0, gaps = 0;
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
    // A copy of the opposite arc's rcap: the breadth-first searches backwards read it with the
    // node's own arcs instead of at a random place (they were half of the solve on 3M nodes).
    Capacity back_rcap;
  };
  void pushAlong(int arc, Capacity x) {
    Arc& a = arcs_[arc];
    Arc& r = arcs_[a.rev];
    a.rcap -= x;
    r.back_rcap = a.rcap;
    r.rcap += x;
    a.back_rcap = r.rcap;
  }
  struct Node {
    Capacity excess;  // non-zero only at roots: > 0 strong, <= 0 weak
    int first_arc;    // CSR offset; node num_nodes_ is a sentinel
    int current;      // current arc: where the search for a merger arc resumes
    int label;        // valid, monotone label; top_label_ = never processed
    int parent;       // parent node, or -1 for a root
    int parent_arc;   // arc node→parent (the way excess is pushed), -1 for a root
    int first_child;  // children: a doubly linked list
    int next_sibling;
    int prev_sibling;
    int scan_child;      // the depth-first walk's next child to look at
    int next_in_bucket;  // the strong roots' FIFO buckets
  };

  void checkNode(int node) const;
  void buildCsr();
  bool run(Capacity infinity_substitute);
  void applyWarmStart();
  void pushWaves();
  void globalRelabel();
  bool processRoot(int root);
  bool merge(int tail, int arc);
  void attach(int child, int parent, int arc);
  void detach(int child);
  void addStrongRoot(int node);
  int popLowestStrongRoot();
  void labelSourceSide();
  Capacity cutCapacity() const;
  Capacity finiteSubstituteForInfinity() const;

  int num_nodes_ = 0;
  detail::LargeArray<Edge> edges_;
  detail::LargeArray<Capacity> source_cap_;
  detail::LargeArray<Capacity> sink_cap_;

  detail::LargeArray<Node> nodes_;
  // Valid, monotone labels; top_label_: never processed. Apart from the nodes: the scans for
  // merger arcs and the global relabels read the labels of neighbours.
  detail::LargeArray<int> label_;
  detail::LargeArray<Arc> arcs_;
  detail::LargeArray<Capacity> arc_cap_;  // original capacity of each CSR arc
  // Per-solve working arrays of n + 2 or n entries, in huge pages too (a first touch of a 4 KiB
  // page costs a trap).
  detail::LargeArray<int> bucket_head_, bucket_tail_;
  detail::LargeArray<int> label_count_;  // nodes per label
  bool gap_ = false;                     // a label fell empty: phase 1 is over
  detail::LargeArray<int> queue_;
  detail::LargeArray<int> wave_distance_;
  int lowest_bucket_ = 0;
  int top_label_ = 0;
  std::int64_t work_since_relabel_ = 0;
  std::vector<std::uint8_t> source_side_;
  std::vector<int> warm_order_, warm_downhill_;
  Statistics statistics_;
  CancelPoll cancel_poll_;

  bool csr_valid_ = false;
  bool solved_ = false;
  Capacity flow_ = 0;
};

}  // namespace grabcut3d
