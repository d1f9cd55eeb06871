#include "grabcut3d/algorithm/hpf_max_flow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "max_flow_checks.h"

namespace grabcut3d {

namespace {

constexpr HpfMaxFlow::Capacity kInf = std::numeric_limits<HpfMaxFlow::Capacity>::infinity();
constexpr int kNone = -1;

}  // namespace

HpfMaxFlow::HpfMaxFlow(int num_nodes) {
  reset(num_nodes);
}

void HpfMaxFlow::reset(int num_nodes) {
  if (num_nodes < 0) throw std::invalid_argument("HpfMaxFlow::reset: negative node count");
  num_nodes_ = num_nodes;
  edges_.clear();
  source_cap_.assign(num_nodes, 0);
  sink_cap_.assign(num_nodes, 0);
  nodes_.clear();
  arcs_.clear();
  arc_cap_.clear();
  source_side_.clear();
  warm_order_.clear();
  warm_downhill_.clear();
  csr_valid_ = solved_ = false;
  flow_ = 0;
}

void HpfMaxFlow::reserveEdges(std::size_t num_edges) {
  edges_.reserve(num_edges);
}

void HpfMaxFlow::checkNode(int node) const {
  max_flow_checks::checkNode("HpfMaxFlow", node, num_nodes_);
}

void HpfMaxFlow::addEdge(int i, int j, Capacity cap_ij, Capacity cap_ji) {
  max_flow_checks::checkEdge("HpfMaxFlow", i, j, cap_ij, cap_ji, num_nodes_, edges_.size());
  edges_.push_back({i, j, cap_ij, cap_ji});
  csr_valid_ = false;
}

void HpfMaxFlow::setTerminalCapacities(int node, Capacity from_source, Capacity to_sink) {
  max_flow_checks::checkTerminals("HpfMaxFlow", node, from_source, to_sink, num_nodes_);
  source_cap_[node] = from_source;
  sink_cap_[node] = to_sink;
}

bool HpfMaxFlow::isSourceSide(int node) const {
  if (!solved_) throw std::logic_error("HpfMaxFlow::isSourceSide: no solve() has finished");
  checkNode(node);
  return source_side_[node] != 0;
}

void HpfMaxFlow::setWarmStart(std::vector<int> order, std::vector<int> downhill) {
  max_flow_checks::checkWarmStart("HpfMaxFlow", order, downhill, num_nodes_);
  warm_order_ = std::move(order);
  warm_downhill_ = std::move(downhill);
}

HpfMaxFlow::Capacity HpfMaxFlow::solve() {
  if (!csr_valid_) buildCsr();
  solved_ = false;  // a cancelled solve leaves no cut to read
  // An infinite push (inf - inf) restarts with big finite weights: the same minimum cuts unless
  // the hard constraints conflict, and then the most sensible cut.
  if (!run(kInf)) run(finiteSubstituteForInfinity());
  labelSourceSide();
  flow_ = cutCapacity();
  solved_ = true;
  return flow_;
}

void HpfMaxFlow::buildCsr() {
  const int n = num_nodes_;
  nodes_.assign(n + 1, Node{});
  label_.assign(n, 0);
  // Counting sort of arcs by tail; iterating edges in insertion order keeps it stable.
  std::vector<int> pos(n + 1, 0);
  for (const Edge& e : edges_) {
    ++pos[e.i + 1];
    ++pos[e.j + 1];
  }
  for (int v = 0; v < n; ++v) pos[v + 1] += pos[v];
  for (int v = 0; v <= n; ++v) nodes_[v].first_arc = pos[v];
  arcs_.assign(2 * edges_.size(), Arc{0, 0, 0, 0});
  arc_cap_.assign(2 * edges_.size(), 0);
  for (const Edge& e : edges_) {
    const int a = pos[e.i]++;
    const int b = pos[e.j]++;
    arcs_[a] = {e.j, b, e.cap_ij, e.cap_ji};
    arcs_[b] = {e.i, a, e.cap_ji, e.cap_ij};
    arc_cap_[a] = e.cap_ij;
    arc_cap_[b] = e.cap_ji;
  }
  csr_valid_ = true;
}

HpfMaxFlow::Capacity HpfMaxFlow::finiteSubstituteForInfinity() const {
  return max_flow_checks::finiteSubstituteForInfinity(source_cap_, sink_cap_, arc_cap_);
}

bool HpfMaxFlow::run(Capacity infinity_substitute) {
  cancel_poll_.poll();
  auto sub = [infinity_substitute](Capacity c) { return std::isinf(c) ? infinity_substitute : c; };
  const int n = num_nodes_;
  for (int v = 0; v < n; ++v) {
    if (std::isinf(sub(source_cap_[v])) && std::isinf(sub(sink_cap_[v]))) return false;
  }
  for (std::size_t a = 0; a < arcs_.size(); ++a) arcs_[a].rcap = sub(arc_cap_[a]);
  for (Arc& arc : arcs_) arc.back_rcap = arcs_[arc.rev].rcap;
  statistics_ = Statistics();
  for (int v = 0; v < n; ++v) {
    Node& node = nodes_[v];
    // Both terminal arcs saturated: min(cs, ct) goes straight through, the rest stays at v.
    node.excess = sub(source_cap_[v]) - sub(sink_cap_[v]);
    node.current = node.first_arc;
    label_[v] = 1;
    node.parent = node.parent_arc = kNone;
    node.first_child = node.next_sibling = node.prev_sibling = kNone;
    node.scan_child = node.next_in_bucket = kNone;
  }
  queue_.reserve(n);  // once: every search's queue holds each node at most once
  applyWarmStart();
  pushWaves();
  // A node that reaches a deficit at all does so within n - 1 arcs, so its valid label is <= n.
  top_label_ = n + 1;
  bucket_head_.assign(top_label_ + 1, kNone);
  bucket_tail_.assign(top_label_ + 1, kNone);
  label_count_.assign(top_label_ + 1, 0);
  globalRelabel();
  // A global relabel costs O(n + m); it is repeated once 2 (n + m) of work has been done since
  // the last. Measured on the 3.0M-node huge box: every n + m, 59 relabels (without waves) and
  // 10.9 s; every 2 (n + m), 18 relabels, still a third of the solve; 4 or 8 times rarer, the
  // merger scans and relabels grew about as much as that saved, and the 244k-node loose box
  // slowed down.
  const std::int64_t relabel_period =
      2 * (static_cast<std::int64_t>(n) + std::int64_t(arcs_.size()));
  gap_ = false;
  for (int root; !gap_ && (root = popLowestStrongRoot()) != kNone;) {
    cancel_poll_.poll();
    if (!processRoot(root)) return false;
    if (work_since_relabel_ > relabel_period) globalRelabel();
  }
  return true;
}

void HpfMaxFlow::applyWarmStart() {
  // Pushing x along v→p changes v's excess and p's by x: every cut keeps its capacity.
  for (int v : warm_order_) {
    const int p = warm_downhill_[v];
    Capacity supply = nodes_[v].excess;
    if (p < 0 || !(supply > 0) || std::isinf(supply)) continue;
    for (int a = nodes_[v].first_arc, end = nodes_[v + 1].first_arc; a < end; ++a) {
      if (arcs_[a].head != p) continue;
      const Capacity x = std::min(supply, arcs_[a].rcap);
      if (!(x > 0) || std::isinf(x)) continue;
      pushAlong(a, x);
      nodes_[v].excess -= x;
      nodes_[p].excess += x;
      supply -= x;
    }
  }
}

void HpfMaxFlow::pushWaves() {
  // IbfsMaxFlow::pushWaves' waves (see there): pushes down exact distances to the deficits,
  // farthest first, so the spread excess of a weak data term merges and moves in bulk before
  // the trees carry it one root at a time. Measured on the 3.0M-node huge box: 6-10 waves cut
  // the push arcs of the mergers from 4.8e8 to 1.7e8 and the solve from 8-11 s to 5-6 s; more
  // waves cost more than they save. Waves go on while one absorbs kWaveGain of the excess left.
  constexpr double kWaveGain = 0.01;
  constexpr int kMaxWaves = 8;
  const int n = num_nodes_;
  auto finiteExcess = [&] {
    Capacity sum = 0;
    for (int v = 0; v < n; ++v)
      if (nodes_[v].excess > 0 && !std::isinf(nodes_[v].excess)) sum += nodes_[v].excess;
    return sum;
  };
  Capacity excess = finiteExcess();
  auto& distance = wave_distance_;
  for (int wave = 0; wave < kMaxWaves && excess > 0; ++wave) {
    ++statistics_.waves;
    cancel_poll_.poll();
    distance.assign(n, -1);
    queue_.clear();
    for (int v = 0; v < n; ++v) {
      if (nodes_[v].excess < 0) {
        distance[v] = 0;
        queue_.push_back(v);
      }
    }
    for (std::size_t k = 0; k < queue_.size(); ++k) {
      const int v = queue_[k];
      for (int a = nodes_[v].first_arc, end = nodes_[v + 1].first_arc; a < end; ++a) {
        const int u = arcs_[a].head;
        if (distance[u] < 0 && arcs_[a].back_rcap > 0) {
          distance[u] = distance[v] + 1;
          queue_.push_back(u);
        }
      }
    }
    for (std::size_t k = queue_.size(); k-- > 0;) {
      const int u = queue_[k];
      if (!(nodes_[u].excess > 0)) continue;
      const int below = distance[u] - 1;
      for (int a = nodes_[u].first_arc, end = nodes_[u + 1].first_arc; a < end; ++a) {
        const int v = arcs_[a].head;
        if (distance[v] != below || !(arcs_[a].rcap > 0)) continue;
        const Capacity x = std::min(nodes_[u].excess, arcs_[a].rcap);
        if (std::isinf(x)) continue;
        pushAlong(a, x);
        nodes_[u].excess -= x;
        nodes_[v].excess += x;
        if (!(nodes_[u].excess > 0)) break;
      }
    }
    const Capacity left = finiteExcess();
    const bool stalled = !(excess - left >= kWaveGain * excess);
    excess = left;
    if (stalled) break;
  }
}

void HpfMaxFlow::globalRelabel() {
  // Exact distances to the deficits through residual arcs (a breadth-first search backwards):
  // valid labels; a node that reaches no deficit gets the top label and is never processed.
  ++statistics_.global_relabels;
  work_since_relabel_ = 0;
  const int n = num_nodes_;
  queue_.clear();
  for (int v = 0; v < n; ++v) {
    Node& node = nodes_[v];
    node.current = node.first_arc;
    if (node.excess < 0) {  // only roots hold an excess
      label_[v] = 1;
      queue_.push_back(v);
    } else {
      label_[v] = top_label_;
    }
  }
  for (std::size_t k = 0; k < queue_.size(); ++k) {
    cancel_poll_.poll();
    const int v = queue_[k];
    const int next_label = label_[v] + 1;
    for (int a = nodes_[v].first_arc, end = nodes_[v + 1].first_arc; a < end; ++a) {
      const int u = arcs_[a].head;
      if (label_[u] == top_label_ && arcs_[a].back_rcap > 0) {
        label_[u] = next_label;
        queue_.push_back(u);
      }
    }
  }
  // Monotony (a child's label at least its parent's): tree arcs that break it are split; their
  // tails become roots without excess, i.e. weak.
  for (int v = 0; v < n; ++v) {
    const int p = nodes_[v].parent;
    if (p != kNone && label_[v] < label_[p]) detach(v);
  }
  std::fill(label_count_.begin(), label_count_.end(), 0);
  for (int v = 0; v < n; ++v) ++label_count_[label_[v]];
  std::fill(bucket_head_.begin(), bucket_head_.end(), kNone);
  std::fill(bucket_tail_.begin(), bucket_tail_.end(), kNone);
  lowest_bucket_ = top_label_;
  for (int v = 0; v < n; ++v) {
    if (nodes_[v].parent == kNone && nodes_[v].excess > 0) addStrongRoot(v);
  }
}

void HpfMaxFlow::addStrongRoot(int node) {
  Node& nd = nodes_[node];
  const int label = label_[node];
  if (label >= top_label_) return;  // reaches no deficit: stays strong, never processed
  nd.next_in_bucket = kNone;
  if (bucket_tail_[label] == kNone) {
    bucket_head_[label] = node;
  } else {
    nodes_[bucket_tail_[label]].next_in_bucket = node;
  }
  bucket_tail_[label] = node;
  lowest_bucket_ = std::min(lowest_bucket_, label);
}

int HpfMaxFlow::popLowestStrongRoot() {
  // A root waits in one bucket at most: only the root being processed, split tails (new roots)
  // and the weak root a merger reaches change their strength or label, outside global relabels.
  while (lowest_bucket_ < top_label_) {
    const int v = bucket_head_[lowest_bucket_];
    if (v == kNone) {
      ++lowest_bucket_;
      continue;
    }
    bucket_head_[lowest_bucket_] = nodes_[v].next_in_bucket;
    if (bucket_head_[lowest_bucket_] == kNone) bucket_tail_[lowest_bucket_] = kNone;
    nodes_[v].next_in_bucket = kNone;
    return v;
  }
  return kNone;
}

bool HpfMaxFlow::processRoot(int root) {
  ++statistics_.roots_processed;
  const int label = label_[root];
  // Depth-first over the tree's nodes of the root's label (monotony: they hang together below
  // the root); a node is relabelled once its children of that label are.
  int u = root;
  nodes_[u].scan_child = nodes_[u].first_child;
  for (;;) {
    Node& nu = nodes_[u];
    const int end = nodes_[u + 1].first_arc;
    for (int a = nu.current; a < end; ++a) {
      // Every node one label below the lowest strong root is weak.
      if (arcs_[a].rcap > 0 && label_[arcs_[a].head] == label - 1) {
        statistics_.arc_scans += a - nu.current + 1;
        work_since_relabel_ += a - nu.current + 1;
        nu.current = a;
        return merge(u, a);
      }
    }
    statistics_.arc_scans += end - nu.current;
    work_since_relabel_ += end - nu.current + 1;
    nu.current = end;
    // No merger arc at u: the next child of the same label, else relabel u and go up.
    for (;;) {
      Node& nd = nodes_[u];
      int c = nd.scan_child;
      while (c != kNone && label_[c] != label) c = nodes_[c].next_sibling;
      if (c != kNone) {
        nd.scan_child = nodes_[c].next_sibling;
        u = c;
        nodes_[u].scan_child = nodes_[u].first_child;
        break;
      }
      // Every residual arc out of u leads to a label >= label: label + 1 stays valid.
      ++statistics_.relabels;
      --label_count_[label];
      ++label_count_[label + 1];
      label_[u] = label + 1;
      nd.current = nd.first_arc;
      if (u == root) {
        // A gap: no node holds `label` any more. A residual path drops at most one label per
        // arc, so no node above reaches a deficit, and every strong node is above (none was
        // below the lowest strong root): phase 1 is over.
        if (label_count_[label] == 0) {
          ++statistics_.gaps;
          gap_ = true;
          return true;
        }
        addStrongRoot(root);
        return true;
      }
      u = nd.parent;
    }
  }
}

void HpfMaxFlow::attach(int child, int parent, int arc) {
  Node& c = nodes_[child];
  Node& p = nodes_[parent];
  c.parent = parent;
  c.parent_arc = arc;
  c.prev_sibling = kNone;
  c.next_sibling = p.first_child;
  if (p.first_child != kNone) nodes_[p.first_child].prev_sibling = child;
  p.first_child = child;
}

void HpfMaxFlow::detach(int child) {
  Node& c = nodes_[child];
  if (c.prev_sibling != kNone) {
    nodes_[c.prev_sibling].next_sibling = c.next_sibling;
  } else {
    nodes_[c.parent].first_child = c.next_sibling;
  }
  if (c.next_sibling != kNone) nodes_[c.next_sibling].prev_sibling = c.prev_sibling;
  c.parent = c.parent_arc = kNone;
  c.next_sibling = c.prev_sibling = kNone;
}

bool HpfMaxFlow::merge(int tail, int arc) {
  ++statistics_.mergers;
  // Re-root the strong tree at `tail` (the path from it to the root turns round) and hang it
  // below the weak node the merger arc leads to.
  int old_root = tail;
  for (int x = tail, new_parent = arcs_[arc].head, new_arc = arc; x != kNone;) {
    const int old_parent = nodes_[x].parent;
    const int old_arc = nodes_[x].parent_arc;
    if (old_parent != kNone) detach(x);
    attach(x, new_parent, new_arc);
    old_root = x;
    new_parent = x;
    new_arc = old_arc != kNone ? arcs_[old_arc].rev : kNone;
    x = old_parent;
  }
  // Push the old root's excess towards the weak root. An arc that cannot take all of it is
  // saturated and split: its tail keeps the rest as a strong root.
  for (int x = old_root;;) {
    const int p = nodes_[x].parent;
    if (p == kNone) {
      if (nodes_[x].excess > 0) addStrongRoot(x);  // the weak root's deficit is used up
      return true;
    }
    ++statistics_.push_arcs;
    ++work_since_relabel_;
    const int up = nodes_[x].parent_arc;
    Capacity& excess = nodes_[x].excess;
    if (excess > arcs_[up].rcap) {
      const Capacity moved = arcs_[up].rcap;
      excess -= moved;
      pushAlong(up, moved);  // leaves exactly 0
      nodes_[p].excess += moved;
      ++statistics_.splits;
      detach(x);
      addStrongRoot(x);
      if (!(moved > 0)) return true;
    } else {
      if (std::isinf(excess)) return false;  // infinite excess over an infinite arc
      pushAlong(up, excess);
      nodes_[p].excess += excess;
      excess = 0;
    }
    x = p;
  }
}

void HpfMaxFlow::labelSourceSide() {
  // Breadth-first search from the nodes with a positive excess along residual arcs.
  source_side_.assign(num_nodes_, 0);
  queue_.clear();
  for (int v = 0; v < num_nodes_; ++v) {
    if (nodes_[v].excess > 0) {
      source_side_[v] = 1;
      queue_.push_back(v);
    }
  }
  for (std::size_t k = 0; k < queue_.size(); ++k) {
    const int p = queue_[k];
    for (int a = nodes_[p].first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
      const int q = arcs_[a].head;
      if (!source_side_[q] && arcs_[a].rcap > 0) {
        source_side_[q] = 1;
        queue_.push_back(q);
      }
    }
  }
}

HpfMaxFlow::Capacity HpfMaxFlow::cutCapacity() const {
  // The capacities given, not the substitutes: +infinity when the cut breaks a hard constraint.
  Capacity cut = 0;
  for (int v = 0; v < num_nodes_; ++v) {
    cut += source_side_[v] ? sink_cap_[v] : source_cap_[v];
    if (!source_side_[v]) continue;
    for (int a = nodes_[v].first_arc, end = nodes_[v + 1].first_arc; a < end; ++a) {
      if (!source_side_[arcs_[a].head]) cut += arc_cap_[a];
    }
  }
  return cut;
}

}  // namespace grabcut3d
