#include "grabcut3d/algorithm/ibfs_max_flow.h"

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

constexpr IbfsMaxFlow::Capacity kInf = std::numeric_limits<IbfsMaxFlow::Capacity>::infinity();

inline int treeIndex(std::uint8_t tree) {
  return tree - 1;
}

}  // namespace

IbfsMaxFlow::IbfsMaxFlow(int num_nodes) {
  reset(num_nodes);
}

void IbfsMaxFlow::reset(int num_nodes) {
  if (num_nodes < 0) throw std::invalid_argument("IbfsMaxFlow::reset: negative node count");
  num_nodes_ = num_nodes;
  edges_.clear();
  source_cap_.assign(num_nodes, 0);
  sink_cap_.assign(num_nodes, 0);
  nodes_.clear();
  arcs_.clear();
  arc_cap_.clear();
  terminal_flow_.clear();
  source_side_.clear();
  warm_order_.clear();
  warm_downhill_.clear();
  csr_valid_ = solved_ = false;
  flow_ = 0;
}

void IbfsMaxFlow::reserveEdges(std::size_t num_edges) {
  edges_.reserve(num_edges);
}

void IbfsMaxFlow::checkNode(int node) const {
  max_flow_checks::checkNode("IbfsMaxFlow", node, num_nodes_);
}

void IbfsMaxFlow::addEdge(int i, int j, Capacity cap_ij, Capacity cap_ji) {
  max_flow_checks::checkEdge("IbfsMaxFlow", i, j, cap_ij, cap_ji, num_nodes_, edges_.size());
  edges_.push_back({i, j, cap_ij, cap_ji});
  csr_valid_ = false;
}

void IbfsMaxFlow::setTerminalCapacities(int node, Capacity from_source, Capacity to_sink) {
  max_flow_checks::checkTerminals("IbfsMaxFlow", node, from_source, to_sink, num_nodes_);
  source_cap_[node] = from_source;
  sink_cap_[node] = to_sink;
}

bool IbfsMaxFlow::isSourceSide(int node) const {
  if (!solved_) throw std::logic_error("IbfsMaxFlow::isSourceSide: no solve() has finished");
  checkNode(node);
  return source_side_[node] != 0;
}

IbfsMaxFlow::Capacity IbfsMaxFlow::solve() {
  if (!csr_valid_) buildCsr();
  solved_ = false;  // a cancelled solve leaves no cut to read
  if (initFromScratch(kInf) && run()) {
    flow_ = computeFlow();
  } else {
    // Conflicting hard constraints: the most sensible cut with big finite weights.
    initFromScratch(finiteSubstituteForInfinity());
    run();
    flow_ = kInf;
  }
  labelSourceSide();
  solved_ = true;
  return flow_;
}

void IbfsMaxFlow::buildCsr() {
  const int n = num_nodes_;
  nodes_.assign(n + 1, Node{0, 0, kNoParent, 0, 0, 0, kFree});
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
  csr_valid_ = true;
}

IbfsMaxFlow::Capacity IbfsMaxFlow::finiteSubstituteForInfinity() const {
  return max_flow_checks::finiteSubstituteForInfinity(source_cap_, sink_cap_, arc_cap_);
}

bool IbfsMaxFlow::initFromScratch(Capacity infinity_substitute) {
  auto sub = [infinity_substitute](Capacity c) { return std::isinf(c) ? infinity_substitute : c; };
  for (int v = 0; v < num_nodes_; ++v) {
    if (std::isinf(sub(source_cap_[v])) && std::isinf(sub(sink_cap_[v]))) return false;
  }
  for (std::size_t a = 0; a < arcs_.size(); ++a) arcs_[a].rcap = sub(arc_cap_[a]);
  for (auto& list : frontier_) list.clear();
  for (auto& list : orphans_) list.clear();
  // Left filled when a cancelled solve stopped while orphans settled.
  for (auto& bucket : orphan_buckets_) bucket.clear();
  processing_ = -1;
  next_.clear();
  pass_ = 0;
  pass_tree_ = -1;
  top_[0] = top_[1] = 1;
  statistics_ = Statistics();
  for (int v = 0; v < num_nodes_; ++v) {
    // min(cs, ct) goes straight through both terminal arcs; computeFlow() accounts for it.
    nodes_[v].tr = sub(source_cap_[v]) - sub(sink_cap_[v]);
    terminal_flow_[v] = 0;
  }
  applyWarmStart();
  pushWaves();
  for (int v = 0; v < num_nodes_; ++v) {
    Node& node = nodes_[v];
    node.current = node.first_arc;
    node.scanned = 0;
    if (node.tr != 0) {
      node.tree = node.tr > 0 ? kSourceTree : kSinkTree;
      node.parent = kTerminal;
      node.label = 1;
      frontier_[treeIndex(node.tree)].push_back(v);
    } else {
      node.tree = kFree;
      node.parent = kNoParent;
      node.label = 0;
    }
  }
  return true;
}

void IbfsMaxFlow::setWarmStart(std::vector<int> order, std::vector<int> downhill) {
  max_flow_checks::checkWarmStart("IbfsMaxFlow", order, downhill, num_nodes_);
  warm_order_ = std::move(order);
  warm_downhill_ = std::move(downhill);
}

void IbfsMaxFlow::applyWarmStart() {
  // Pushing x along v→p changes v's supply and p's deficit by x: every cut keeps its capacity.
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

void IbfsMaxFlow::pushWaves() {
  // Waves of pushes downhill (Goldberg-Tarjan pushes along exact distance labels, without the
  // relabels): a breadth-first search from the deficits backwards through residual arcs gives
  // each node its distance; then, farthest first, every node with excess pushes it to
  // neighbours one step closer, as far as their arcs allow. The excess of many nodes merges as
  // it goes, so one wave moves the spread supply of a weak data term in one sweep, where
  // augmenting paths would carry each node's share alone. Waves go on while one absorbs at least
  // kWaveGain of the excess still finite and positive. Measured on the bench's networks: the
  // huge boxes absorb 10 % in the first wave and 1-2 % per wave after a dozen; at 1 % the
  // 3.0M-node box stopped after 5 waves and took 49.5 s, at 0.1 % after 73 waves and 32 s (a wave
  // costs about 0.1 s there). Where the excess left is the object's own, trapped (the tight and
  // loose boxes), the first or second wave absorbs almost nothing and they stop. Every push is
  // an exact reparametrisation.
  constexpr double kWaveGain = 0.001;
  constexpr int kMaxWaves = 100;
  const int n = num_nodes_;
  auto finiteExcess = [&] {
    Capacity sum = 0;
    for (int v = 0; v < n; ++v)
      if (nodes_[v].tr > 0 && !std::isinf(nodes_[v].tr)) sum += nodes_[v].tr;
    return sum;
  };
  Capacity excess = finiteExcess();
  for (int wave = 0; wave < kMaxWaves && excess > 0; ++wave) {
    cancel_poll_.poll();
    ++statistics_.waves;
    wave_distance_.assign(n, -1);
    wave_queue_.clear();
    for (int v = 0; v < n; ++v) {
      if (nodes_[v].tr < 0) {
        wave_distance_[v] = 0;
        wave_queue_.push_back(v);
      }
    }
    for (std::size_t k = 0; k < wave_queue_.size(); ++k) {
      const int v = wave_queue_[k];
      for (int a = nodes_[v].first_arc, end = nodes_[v + 1].first_arc; a < end; ++a) {
        const int u = arcs_[a].head;
        if (wave_distance_[u] < 0 && arcs_[arcs_[a].rev].rcap > 0) {
          wave_distance_[u] = wave_distance_[v] + 1;
          wave_queue_.push_back(u);
        }
      }
    }
    // Farthest first (the reverse of the search's order), so excess pushed one step down is
    // pushed on in the same wave.
    for (std::size_t k = wave_queue_.size(); k-- > 0;) {
      const int u = wave_queue_[k];
      if (!(nodes_[u].tr > 0)) continue;
      const int below = wave_distance_[u] - 1;
      for (int a = nodes_[u].first_arc, end = nodes_[u + 1].first_arc; a < end; ++a) {
        const int v = arcs_[a].head;
        if (wave_distance_[v] != below || !(arcs_[a].rcap > 0)) continue;
        const Capacity x = std::min(nodes_[u].tr, arcs_[a].rcap);
        if (std::isinf(x)) continue;  // infinite excess over an infinite arc: left to the search
        arcs_[a].rcap -= x;
        arcs_[arcs_[a].rev].rcap += x;
        nodes_[u].tr -= x;
        terminal_flow_[u] += x;
        nodes_[v].tr += x;
        terminal_flow_[v] -= x;
        if (!(nodes_[u].tr > 0)) break;
      }
    }
    const Capacity left = finiteExcess();
    const bool stalled = !(excess - left >= kWaveGain * excess);
    excess = left;
    if (stalled) break;
  }
}

int IbfsMaxFlow::maxLabel(std::uint8_t tree) const {
  const int t = treeIndex(tree);
  return top_[t] + (pass_tree_ == t ? 1 : 0);
}

bool IbfsMaxFlow::run() {
  for (;;) {
    // The tree with fewer nodes on its top level grows next; an empty top level means that
    // tree is closed in the residual graph: no augmenting path is left.
    // Source roots turn into sink roots (becomeSinkRoot), never the other way round: only the
    // sink tree's closure proves that no augmenting path is left, so the source tree grows only
    // while it has a top level and the sink tree too.
    const int sink = treeIndex(kSinkTree);
    if (frontier_[sink].empty()) break;
    const int source = treeIndex(kSourceTree);
    const std::uint8_t tree =
        !frontier_[source].empty() && frontier_[source].size() <= frontier_[sink].size()
            ? kSourceTree
            : kSinkTree;
    const int t = treeIndex(tree);
    pass_tree_ = t;
    ++pass_;
    ++statistics_.passes;
    next_.clear();
    const int level = top_[t];
    // Index loop: the list is not appended to during its own pass (see adopt()).
    for (std::size_t k = 0; k < frontier_[t].size(); ++k) {
      cancel_poll_.poll();
      const int p = frontier_[t][k];
      Node& np = nodes_[p];
      if (np.tree != tree || np.label != level || np.scanned == pass_) continue;
      np.scanned = pass_;
      for (int a = np.first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
        // The residual arc leaving the tree: p→q in S, q→p in T.
        const int q = arcs_[a].head;
        const int out = tree == kSourceTree ? a : arcs_[a].rev;
        if (arcs_[out].rcap <= 0) continue;
        Node& nq = nodes_[q];
        if (nq.tree == kFree) {
          nq.tree = tree;
          nq.parent = arcs_[a].rev;  // q→p
          nq.current = nq.parent;
          nq.label = level + 1;
          next_.push_back(q);
        } else if (nq.tree != tree) {
          if (!augment(out)) return false;
          processOrphans();
          if (np.tree != tree || np.label != level) break;  // p left the level
          --a;  // the arc may still be residual, q may still be in the other tree
        }
      }
    }
    frontier_[t].swap(next_);
    next_.clear();
    ++top_[t];
    pass_tree_ = -1;
  }
  return true;
}

bool IbfsMaxFlow::augment(int arc) {
  const int u = arcs_[arcs_[arc].rev].head;  // source-tree end
  const int v = arcs_[arc].head;             // sink-tree end
  Capacity delta = arcs_[arc].rcap;
  int r = u;
  ++statistics_.augmentations;
  for (int c; (c = nodes_[r].parent) != kTerminal; r = arcs_[c].head) {
    delta = std::min(delta, arcs_[arcs_[c].rev].rcap);
    ++statistics_.path_arcs;
  }
  const int source_root = r;
  r = v;
  for (int c; (c = nodes_[r].parent) != kTerminal; r = arcs_[c].head) {
    delta = std::min(delta, arcs_[c].rcap);
    ++statistics_.path_arcs;
  }
  delta = std::min(delta, -nodes_[r].tr);
  // The source root's excess does not bound the push (the excess idea of EIBFS): where the
  // supply is weak and spread, one push moves what the path carries, and the root, left with a
  // deficit, becomes a root of the sink tree that its neighbours fill over short paths. Every
  // push is exact reparametrisation, so the cut is unchanged. Only an infinite path is bounded
  // by the root (an all-infinite one would create inf - inf: the constraints conflict).
  if (std::isinf(delta)) delta = std::min(delta, nodes_[source_root].tr);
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
  if (nodes_[r].tr == 0) {
    makeOrphan(r);
  } else if (nodes_[r].tr < 0) {
    becomeSinkRoot(r);
  }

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

void IbfsMaxFlow::becomeSinkRoot(int p) {
  // A deficit makes p a root of the sink tree, on its top level (still to be scanned), so the
  // residual arcs into p from the source tree are found when it is.
  ++statistics_.sink_roots;
  orphanChildren(p);
  Node& np = nodes_[p];
  const int t = treeIndex(kSinkTree);
  np.tree = kSinkTree;
  np.parent = kTerminal;
  np.current = np.first_arc;
  np.label = maxLabel(kSinkTree);
  if (pass_tree_ == t) {
    next_.push_back(p);
  } else {
    frontier_[t].push_back(p);
  }
}

void IbfsMaxFlow::makeOrphan(int p) {
  ++statistics_.orphans;
  Node& np = nodes_[p];
  np.parent = kOrphan;
  const int t = treeIndex(np.tree);
  if (processing_ != t) {
    orphans_[t].push_back(p);
    return;
  }
  // During the tree's orphan processing: in the bucket of its label, always above the one
  // being processed (children are one label above their parent).
  if (static_cast<std::size_t>(np.label) >= orphan_buckets_.size()) {
    orphan_buckets_.resize(np.label + 1);
  }
  orphan_buckets_[np.label].push_back(p);
  highest_bucket_ = std::max(highest_bucket_, np.label);
}

void IbfsMaxFlow::processOrphans() {
  // The source tree's orphans first, then the sink tree's, each in increasing label order (then
  // first in, first out): an orphan looks for a parent only once every orphan below it has
  // settled, so a relabel is not undone by one further up (IBFS's order).
  for (int t = 0; t < 2; ++t) {
    if (orphans_[t].empty()) continue;
    processing_ = t;
    int lowest = std::numeric_limits<int>::max();
    highest_bucket_ = -1;
    for (int p : orphans_[t]) {
      const int label = nodes_[p].label;
      if (static_cast<std::size_t>(label) >= orphan_buckets_.size()) {
        orphan_buckets_.resize(label + 1);
      }
      orphan_buckets_[label].push_back(p);
      lowest = std::min(lowest, label);
      highest_bucket_ = std::max(highest_bucket_, label);
    }
    orphans_[t].clear();
    for (int label = lowest; label <= highest_bucket_; ++label) {
      // Index loop: adopt() may append to higher buckets only, but the vector of buckets can
      // grow, so the bucket is looked up each time.
      for (std::size_t k = 0; k < orphan_buckets_[label].size(); ++k) {
        cancel_poll_.poll();
        const int p = orphan_buckets_[label][k];
        if (nodes_[p].parent == kOrphan && nodes_[p].label == label) adopt(p);
      }
      orphan_buckets_[label].clear();
    }
    processing_ = -1;
  }
}

void IbfsMaxFlow::adopt(int p) {
  Node& np = nodes_[p];
  const std::uint8_t tree = np.tree;
  const int label = np.label;
  // The residual arc into p from its tree: q→p in S, p→q in T (a is p→q).
  auto residual = [&](int a) {
    return tree == kSourceTree ? arcs_[arcs_[a].rev].rcap > 0 : arcs_[a].rcap > 0;
  };
  // A parent of the same label keeps the children's labels valid. Arcs before the current arc
  // were not eligible when last looked at; missing one that became so only costs a relabel to
  // the same label below.
  for (int a = np.current, end = nodes_[p + 1].first_arc; a < end; ++a) {
    const Node& nq = nodes_[arcs_[a].head];
    if (nq.tree == tree && nq.label == label - 1 && residual(a)) {
      np.parent = a;
      np.current = a;
      return;
    }
  }
  // Relabel: one above the lowest-labelled neighbour with a residual arc into p.
  int best_arc = kNoParent;
  int best_label = std::numeric_limits<int>::max();
  for (int a = np.first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
    const Node& nq = nodes_[arcs_[a].head];
    if (nq.tree == tree && nq.label < best_label && residual(a)) {
      best_label = nq.label;
      best_arc = a;
    }
  }
  const int t = treeIndex(tree);
  if (best_arc < 0 || best_label + 1 > maxLabel(tree)) {
    // No neighbour in the tree, or only ones on the unscanned top level, which will find p when
    // scanned: p leaves the tree.
    ++statistics_.freed;
    orphanChildren(p);
    np.tree = kFree;
    np.parent = kNoParent;
    return;
  }
  np.parent = best_arc;
  np.current = best_arc;
  if (best_label + 1 != label) {
    ++statistics_.relabels;
    np.label = best_label + 1;
    orphanChildren(p);
    // A node on the top level must be one still to be scanned (a neighbour relabelled next to it
    // is freed on that promise), and above it (only during this tree's pass) too.
    if (np.label > top_[t]) {
      next_.push_back(p);
    } else if (np.label == top_[t] && pass_tree_ != t) {
      frontier_[t].push_back(p);
    }
  }
}

void IbfsMaxFlow::orphanChildren(int p) {
  const std::uint8_t tree = nodes_[p].tree;
  for (int a = nodes_[p].first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
    const int q = arcs_[a].head;
    if (nodes_[q].tree == tree && nodes_[q].parent == arcs_[a].rev) makeOrphan(q);
  }
}

void IbfsMaxFlow::labelSourceSide() {
  // Breadth-first search from the nodes with residual source capacity along residual arcs.
  source_side_.assign(num_nodes_, 0);
  std::vector<int> queue;
  for (int v = 0; v < num_nodes_; ++v) {
    if (nodes_[v].tr > 0) {
      source_side_[v] = 1;
      queue.push_back(v);
    }
  }
  for (std::size_t k = 0; k < queue.size(); ++k) {
    const int p = queue[k];
    for (int a = nodes_[p].first_arc, end = nodes_[p + 1].first_arc; a < end; ++a) {
      const int q = arcs_[a].head;
      if (!source_side_[q] && arcs_[a].rcap > 0) {
        source_side_[q] = 1;
        queue.push_back(q);
      }
    }
  }
}

IbfsMaxFlow::Capacity IbfsMaxFlow::computeFlow() const {
  // With g = net flow routed source→node→sink through node v beyond min(cs, ct), the source arc
  // of v carries min(cs, ct + g); written this way it never evaluates inf - inf.
  Capacity flow = 0;
  for (int v = 0; v < num_nodes_; ++v) {
    flow += std::min(source_cap_[v], sink_cap_[v] + terminal_flow_[v]);
  }
  return flow;
}

}  // namespace grabcut3d
