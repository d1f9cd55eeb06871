#include "grabcut3d/algorithm/max_flow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "max_flow_checks.h"

namespace grabcut3d {

namespace {

constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kSourceTree = 1;
constexpr std::uint8_t kSinkTree = 2;

// Special values of Node::parent (real parents are arc indices >= 0).
constexpr int kTerminal = -1;
constexpr int kOrphan = -2;
constexpr int kNoParent = -3;

// Special values of Node::next_active and of the queue ends.
constexpr int kQueueEnd = -1;
constexpr int kNotQueued = -2;

constexpr MaxFlow::Capacity kInf = std::numeric_limits<MaxFlow::Capacity>::infinity();

}  // namespace

MaxFlow::MaxFlow(int num_nodes) {
  reset(num_nodes);
}

void MaxFlow::reset(int num_nodes) {
  if (num_nodes < 0) throw std::invalid_argument("MaxFlow::reset: negative node count");
  num_nodes_ = num_nodes;
  edges_.clear();
  source_cap_.assign(num_nodes, 0);
  sink_cap_.assign(num_nodes, 0);
  nodes_.clear();
  arcs_.clear();
  arc_cap_.clear();
  terminal_flow_.clear();
  changed_.clear();
  is_changed_.clear();
  orphans_.clear();
  warm_order_.clear();
  warm_downhill_.clear();
  active_head_ = active_tail_ = kQueueEnd;
  time_ = 0;
  csr_valid_ = state_valid_ = solved_ = last_solve_reused_ = false;
  flow_ = 0;
}

void MaxFlow::reserveEdges(std::size_t num_edges) {
  edges_.reserve(num_edges);
}

void MaxFlow::checkNode(int node) const {
  max_flow_checks::checkNode("MaxFlow", node, num_nodes_);
}

void MaxFlow::addEdge(int i, int j, Capacity cap_ij, Capacity cap_ji) {
  max_flow_checks::checkEdge("MaxFlow", i, j, cap_ij, cap_ji, num_nodes_, edges_.size());
  edges_.push_back({i, j, cap_ij, cap_ji});
  csr_valid_ = false;
  state_valid_ = false;
}

void MaxFlow::setTerminalCapacities(int node, Capacity from_source, Capacity to_sink) {
  max_flow_checks::checkTerminals("MaxFlow", node, from_source, to_sink, num_nodes_);
  if (source_cap_[node] == from_source && sink_cap_[node] == to_sink) return;
  source_cap_[node] = from_source;
  sink_cap_[node] = to_sink;
  if (!state_valid_) return;  // the next solve starts from scratch anyway
  if (std::isinf(from_source) && std::isinf(to_sink)) {
    // inf - inf has no residual meaning; let the from-scratch path report the infinite flow.
    state_valid_ = false;
    return;
  }
  // Reparametrisation: the flow g already routed through the node stays; what is left of the new
  // capacities is tr = (cs - ct) - g. Any constant added to both terminal capacities shifts all
  // cuts equally, so this is valid even when g exceeds the new capacities (see computeFlow()).
  nodes_[node].tr = (from_source - to_sink) - terminal_flow_[node];
  if (!is_changed_[node]) {
    is_changed_[node] = 1;
    changed_.push_back(node);
  }
}

bool MaxFlow::isSourceSide(int node) const {
  if (!solved_) throw std::logic_error("MaxFlow::isSourceSide: no solve() has finished");
  checkNode(node);
  return nodes_[node].tree == kSourceTree;
}

MaxFlow::Capacity MaxFlow::solve() {
  if (!csr_valid_) buildCsr();
  last_solve_reused_ = reuse_ && state_valid_;
  // Until this solve finishes there is no cut to read, and a cancelled one (Cancelled thrown
  // from run()) leaves half-grown trees that the next solve must not reuse.
  state_valid_ = solved_ = false;
  bool finite;
  if (last_solve_reused_) {
    applyTerminalChanges();
    finite = run();
  } else {
    finite = initFromScratch(kInf) && run();
  }
  if (finite) {
    flow_ = computeFlow();
    state_valid_ = true;
  } else {
    // Conflicting hard constraints: compute the most sensible cut with big finite weights; the
    // state then belongs to a different graph, so the next solve restarts.
    initFromScratch(finiteSubstituteForInfinity());
    run();
    flow_ = kInf;
    state_valid_ = false;
  }
  for (int p : changed_) is_changed_[p] = 0;
  changed_.clear();
  solved_ = true;
  return flow_;
}

void MaxFlow::buildCsr() {
  const int n = num_nodes_;
  nodes_.assign(n + 1, Node{0, 0, 0, kNoParent, kNotQueued, 0, kFree});
  // Counting sort of arcs by tail; iterating edges in insertion order keeps it stable.
  std::vector<int> pos(n + 1, 0);
  for (const Edge& e : edges_) {
    ++pos[e.i + 1];
    ++pos[e.j + 1];
  }
  for (int v = 0; v < n; ++v) pos[v + 1] += pos[v];
  for (int v = 0; v <= n; ++v) nodes_[v].first_arc = pos[v];
  arcs_.assign(2 * edges_.size(), Arc{0, 0, 0});
  arc_cap_.assign(2 * edges_.size(), 0);
  for (const Edge& e : edges_) {
    const int a = pos[e.i]++;
    const int b = pos[e.j]++;
    arcs_[a] = {e.j, b, e.cap_ij};
    arcs_[b] = {e.i, a, e.cap_ji};
    arc_cap_[a] = e.cap_ij;
    arc_cap_[b] = e.cap_ji;
  }
  terminal_flow_.assign(n, 0);
  is_changed_.assign(n, 0);
  changed_.clear();
  csr_valid_ = true;
  state_valid_ = false;
}

MaxFlow::Capacity MaxFlow::finiteSubstituteForInfinity() const {
  return max_flow_checks::finiteSubstituteForInfinity(source_cap_, sink_cap_, arc_cap_);
}

bool MaxFlow::initFromScratch(Capacity infinity_substitute) {
  auto sub = [infinity_substitute](Capacity c) { return std::isinf(c) ? infinity_substitute : c; };
  for (int v = 0; v < num_nodes_; ++v) {
    if (std::isinf(sub(source_cap_[v])) && std::isinf(sub(sink_cap_[v]))) return false;
  }
  for (std::size_t a = 0; a < arcs_.size(); ++a) arcs_[a].rcap = sub(arc_cap_[a]);
  active_head_ = active_tail_ = kQueueEnd;
  orphans_.clear();
  time_ = 0;
  for (int v = 0; v < num_nodes_; ++v) {
    // Sending min(cs, ct) straight through both terminal arcs leaves at most one of them with
    // residual capacity; computeFlow() accounts for that directly routed part.
    nodes_[v].tr = sub(source_cap_[v]) - sub(sink_cap_[v]);
    terminal_flow_[v] = 0;
  }
  applyWarmStart();
  for (int v = 0; v < num_nodes_; ++v) {
    Node& node = nodes_[v];
    node.next_active = kNotQueued;
    if (node.tr > 0) {
      makeRoot(v, kSourceTree);
      activate(v);
    } else if (node.tr < 0) {
      makeRoot(v, kSinkTree);
      activate(v);
    } else {
      node.tree = kFree;
      node.parent = kNoParent;
      node.ts = 0;
      node.dist = 0;
    }
  }
  return true;
}

void MaxFlow::setWarmStart(std::vector<int> order, std::vector<int> downhill) {
  max_flow_checks::checkWarmStart("MaxFlow", order, downhill, num_nodes_);
  warm_order_ = std::move(order);
  warm_downhill_ = std::move(downhill);
}

void MaxFlow::applyWarmStart() {
  // Pushing x along v→p is the same reparametrisation an augmenting path makes at its ends:
  // v's supply and p's deficit both change by x, so every cut keeps its capacity.
  for (int v : warm_order_) {
    const int p = warm_downhill_[v];
    Capacity supply = nodes_[v].tr;
    if (p < 0 || !(supply > 0) || std::isinf(supply)) continue;
    for (int a = nodes_[v].first_arc, end = nodes_[v + 1].first_arc; a < end; ++a) {
      if (arcs_[a].head != p) continue;
      const Capacity x = std::min(supply, arcs_[a].rcap);
      if (!(x > 0) || std::isinf(x)) continue;
      arcs_[a].rcap -= x;
      arcs_[arcs_[a].rev].rcap += x;
      nodes_[v].tr -= x;
      terminal_flow_[v] += x;
      nodes_[p].tr += x;
      terminal_flow_[p] -= x;
      supply -= x;
    }
  }
}

void MaxFlow::applyTerminalChanges() {
  // A fresh stamp: distances recorded before the trees are edited are no longer trusted.
  ++time_;
  std::sort(changed_.begin(), changed_.end());  // call order must not matter
  for (int p : changed_) {
    Node& node = nodes_[p];
    const std::uint8_t want = node.tr > 0 ? kSourceTree : (node.tr < 0 ? kSinkTree : kFree);
    if (node.tree == want) {
      // Same side: only a non-root (or orphaned) node that gained terminal capacity must become a
      // root, otherwise losing its tree path later would wrongly free it.
      if (want != kFree && node.parent != kTerminal) makeRoot(p, want);
    } else if (node.tree == kFree) {
      makeRoot(p, want);
      activate(p);
    } else if (want == kFree) {
      if (node.parent == kTerminal) makeOrphan(p);
    } else {
      // Now connected to the other terminal. Staying in its tree would hide the augmenting path
      // through the node, so detach it like a failed adoption and restart it in the other tree.
      freeNode(p);
      makeRoot(p, want);
      activate(p);
    }
  }
}

bool MaxFlow::run() {
  processOrphans();  // left over from applyTerminalChanges()
  while (active_head_ != kQueueEnd) {
    cancel_poll_.poll();
    const int p = active_head_;
    if (nodes_[p].tree != kFree) {
      const int arc = grow(p);
      if (arc >= 0) {
        ++time_;
        if (!augment(arc)) return false;
        processOrphans();
        continue;  // p stays at the head: it may touch the other tree through more arcs
      }
    }
    // Fully scanned (or freed): passive until some tree change re-activates it.
    active_head_ = nodes_[p].next_active;
    if (active_head_ == kQueueEnd) active_tail_ = kQueueEnd;
    nodes_[p].next_active = kNotQueued;
  }
  return true;
}

// Residual capacity a tree edge needs, given the arc child→parent: flow runs parent→child in the
// source tree and child→parent in the sink tree.
inline MaxFlow::Capacity MaxFlow::treeArcResidual(std::uint8_t tree, int child_arc) const {
  return tree == kSourceTree ? arcs_[arcs_[child_arc].rev].rcap : arcs_[child_arc].rcap;
}

int MaxFlow::grow(int p) {
  const Node& np = nodes_[p];
  const std::uint8_t tree = np.tree;
  for (int a = np.first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
    const int child_arc = arcs_[a].rev;  // q→p, q's parent arc if q joins below p
    if (treeArcResidual(tree, child_arc) <= 0) continue;
    const int q = arcs_[a].head;
    Node& nq = nodes_[q];
    if (nq.tree == kFree) {
      nq.tree = tree;
      nq.parent = child_arc;
      nq.ts = np.ts;
      nq.dist = np.dist + 1;
      activate(q);
    } else if (nq.tree != tree) {
      return tree == kSourceTree ? a : child_arc;  // the arc oriented source tree → sink tree
    } else if (nq.ts <= np.ts && nq.dist > np.dist) {
      // Shorter origin for q. Cannot create a cycle: along every tree path (ts, -dist) strictly
      // increases towards the root, and this test rules out p being below q.
      nq.parent = child_arc;
      nq.ts = np.ts;
      nq.dist = np.dist + 1;
    }
  }
  return -1;
}

bool MaxFlow::augment(int arc) {
  const int u = arcs_[arcs_[arc].rev].head;  // source-tree end
  const int v = arcs_[arc].head;             // sink-tree end
  Capacity delta = arcs_[arc].rcap;
  int r = u;
  for (int c; (c = nodes_[r].parent) != kTerminal; r = arcs_[c].head) {
    delta = std::min(delta, arcs_[arcs_[c].rev].rcap);
  }
  delta = std::min(delta, nodes_[r].tr);
  r = v;
  for (int c; (c = nodes_[r].parent) != kTerminal; r = arcs_[c].head) {
    delta = std::min(delta, arcs_[c].rcap);
  }
  delta = std::min(delta, -nodes_[r].tr);
  // Only an all-infinite path gives an infinite bottleneck; pushing it would create inf - inf.
  if (std::isinf(delta)) return false;

  arcs_[arc].rcap -= delta;
  arcs_[arcs_[arc].rev].rcap += delta;
  // delta is the minimum, so x - delta >= 0 exactly and only bottleneck arcs reach exactly 0.
  r = u;
  for (int c; (c = nodes_[r].parent) != kTerminal;) {
    Arc& down = arcs_[arcs_[c].rev];  // parent→r
    down.rcap -= delta;
    arcs_[c].rcap += delta;
    const int next = arcs_[c].head;
    if (down.rcap == 0) makeOrphan(r);
    r = next;
  }
  nodes_[r].tr -= delta;
  terminal_flow_[r] += delta;
  if (nodes_[r].tr == 0) makeOrphan(r);

  r = v;
  for (int c; (c = nodes_[r].parent) != kTerminal;) {
    Arc& up = arcs_[c];  // r→parent
    up.rcap -= delta;
    arcs_[up.rev].rcap += delta;
    const int next = up.head;
    if (up.rcap == 0) makeOrphan(r);
    r = next;
  }
  nodes_[r].tr += delta;
  terminal_flow_[r] -= delta;
  if (nodes_[r].tr == 0) makeOrphan(r);
  return true;
}

void MaxFlow::processOrphans() {
  // Index loop: adopt() appends new orphans while we iterate.
  for (std::size_t k = 0; k < orphans_.size(); ++k) {
    cancel_poll_.poll();  // one augmentation can orphan millions of nodes
    const int p = orphans_[k];
    // A node queued as orphan may have been re-rooted by applyTerminalChanges() meanwhile.
    if (nodes_[p].parent == kOrphan) adopt(p);
  }
  orphans_.clear();
}

void MaxFlow::adopt(int p) {
  const Node& np = nodes_[p];
  const std::uint8_t tree = np.tree;
  int best_arc = kNoParent;
  int best_dist = std::numeric_limits<int>::max();
  for (int a = np.first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
    if (treeArcResidual(tree, a) <= 0) continue;
    const int q = arcs_[a].head;
    if (nodes_[q].tree != tree) continue;
    const int d = originDistance(q);
    if (d >= 0 && d < best_dist) {
      best_dist = d;
      best_arc = a;
    }
  }
  if (best_arc >= 0) {
    Node& node = nodes_[p];
    node.parent = best_arc;
    node.ts = time_;
    node.dist = best_dist + 1;
  } else {
    freeNode(p);
  }
}

int MaxFlow::originDistance(int q) {
  // Walk up until a terminal, an orphan, or a node already verified in this round (ts == time_:
  // such nodes stay connected for the rest of the round, so their dist can be trusted).
  int d = 0;
  for (int r = q;;) {
    Node& node = nodes_[r];
    if (node.ts == time_) {
      d += node.dist;
      break;
    }
    if (node.parent == kTerminal) {
      node.ts = time_;
      node.dist = 1;
      d += 1;
      break;
    }
    if (node.parent == kOrphan) return -1;
    ++d;
    r = arcs_[node.parent].head;
  }
  // Record exact distances along the verified path so later walks stop early.
  for (int r = q, dd = d; nodes_[r].ts != time_; r = arcs_[nodes_[r].parent].head) {
    nodes_[r].ts = time_;
    nodes_[r].dist = dd--;
  }
  return d;
}

void MaxFlow::freeNode(int p) {
  const std::uint8_t tree = nodes_[p].tree;
  for (int a = nodes_[p].first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
    const int q = arcs_[a].head;
    Node& nq = nodes_[q];
    if (nq.tree != tree) continue;
    // q could grow into p again: it must be rescanned, otherwise a passive q would keep a
    // residual arc leaving its tree and the final source set would not be closed.
    if (treeArcResidual(tree, a) > 0) activate(q);
    if (nq.parent >= 0 && arcs_[nq.parent].head == p) makeOrphan(q);
  }
  nodes_[p].tree = kFree;
  nodes_[p].parent = kNoParent;
}

void MaxFlow::makeRoot(int p, std::uint8_t tree) {
  Node& node = nodes_[p];
  node.tree = tree;
  node.parent = kTerminal;
  node.ts = time_;
  node.dist = 1;
}

void MaxFlow::makeOrphan(int p) {
  nodes_[p].parent = kOrphan;
  orphans_.push_back(p);
}

void MaxFlow::activate(int p) {
  if (nodes_[p].next_active != kNotQueued) return;
  nodes_[p].next_active = kQueueEnd;
  if (active_tail_ == kQueueEnd) {
    active_head_ = p;
  } else {
    nodes_[active_tail_].next_active = p;
  }
  active_tail_ = p;
}

MaxFlow::Capacity MaxFlow::computeFlow() const {
  // With g = net flow routed source→node→sink through node v, the cut capacity of any labelling
  // equals its residual cut capacity plus sum_v min(cs_v, ct_v + g_v). At termination the residual
  // min cut is 0, so this sum is the flow. Written this way it never evaluates inf - inf.
  Capacity flow = 0;
  for (int v = 0; v < num_nodes_; ++v) {
    flow += std::min(source_cap_[v], sink_cap_[v] + terminal_flow_[v]);
  }
  return flow;
}

}  // namespace grabcut3d
