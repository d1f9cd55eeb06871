#include "grabcut3d/algorithm/max_flow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

// GCC reports a false -Wmaybe-uninitialized inside Boost's BK when it is inlined into our code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

namespace grabcut3d {
namespace {

using Capacity = MaxFlow::Capacity;
constexpr Capacity kInf = std::numeric_limits<Capacity>::infinity();

struct TestEdge {
  int i;
  int j;
  Capacity cap_ij;
  Capacity cap_ji;
};

struct Problem {
  int n = 0;
  std::vector<TestEdge> edges;
  std::vector<Capacity> cs;  // source → i
  std::vector<Capacity> ct;  // i → sink
};

using Rng = std::mt19937_64;

// Mix of zero, small integer and real capacities; integer_only keeps every sum exact.
Capacity randomCapacity(Rng& rng, bool integer_only) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = u(rng);
  if (r < 0.15) return 0.0;
  if (integer_only || r < 0.55) {
    return static_cast<double>(std::uniform_int_distribution<int>(1, 10)(rng));
  }
  return 10.0 * u(rng);
}

Problem randomProblem(Rng& rng, int n, double edges_per_node, bool integer_only) {
  Problem p;
  p.n = n;
  p.cs.resize(n);
  p.ct.resize(n);
  for (int v = 0; v < n; ++v) {
    p.cs[v] = randomCapacity(rng, integer_only);
    p.ct[v] = randomCapacity(rng, integer_only);
  }
  std::uniform_int_distribution<int> node(0, n - 1);
  const int m = static_cast<int>(edges_per_node * n);
  for (int k = 0; k < m; ++k) {
    const int i = node(rng);
    const int j = node(rng);
    if (i == j) continue;
    p.edges.push_back({i, j, randomCapacity(rng, integer_only), randomCapacity(rng, integer_only)});
  }
  return p;
}

void load(const Problem& p, MaxFlow& mf) {
  mf.reset(p.n);
  mf.reserveEdges(p.edges.size());
  for (const TestEdge& e : p.edges) mf.addEdge(e.i, e.j, e.cap_ij, e.cap_ji);
  for (int v = 0; v < p.n; ++v) mf.setTerminalCapacities(v, p.cs[v], p.ct[v]);
}

std::vector<bool> labels(const MaxFlow& mf) {
  std::vector<bool> x(mf.numNodes());
  for (int v = 0; v < mf.numNodes(); ++v) x[v] = mf.isSourceSide(v);
  return x;
}

// Capacity of the cut (source side = x true). Conditionals instead of products: 0 * inf is NaN.
Capacity cutCapacity(const Problem& p, const std::vector<bool>& x) {
  Capacity c = 0;
  for (int v = 0; v < p.n; ++v) c += x[v] ? p.ct[v] : p.cs[v];
  for (const TestEdge& e : p.edges) {
    if (x[e.i] && !x[e.j]) c += e.cap_ij;
    if (x[e.j] && !x[e.i]) c += e.cap_ji;
  }
  return c;
}

// Reference solver: Boost.Graph's BK on an explicit graph with source n and sink n + 1. Every
// arc gets its own zero-capacity reverse arc, the simplest layout Boost documents.
Capacity boostMaxFlow(const Problem& p) {
  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  struct EdgeProps {
    double capacity = 0;
    double residual = 0;
    Traits::edge_descriptor reverse;
  };
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS,
                                      boost::no_property, EdgeProps>;
  Graph g(p.n + 2);
  auto add = [&g](int u, int v, double cap) {
    const auto e = boost::add_edge(u, v, g).first;
    const auto r = boost::add_edge(v, u, g).first;
    g[e].capacity = cap;
    g[r].capacity = 0;
    g[e].reverse = r;
    g[r].reverse = e;
  };
  const int s = p.n;
  const int t = p.n + 1;
  for (int v = 0; v < p.n; ++v) {
    add(s, v, p.cs[v]);
    add(v, t, p.ct[v]);
  }
  for (const TestEdge& e : p.edges) {
    add(e.i, e.j, e.cap_ij);
    add(e.j, e.i, e.cap_ji);
  }
  return boost::boykov_kolmogorov_max_flow(
      g, boost::get(&EdgeProps::capacity, g), boost::get(&EdgeProps::residual, g),
      boost::get(&EdgeProps::reverse, g), boost::get(boost::vertex_index, g), s, t);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

void expectNear(Capacity actual, Capacity expected, const char* what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::max<Capacity>(1.0, std::abs(expected))) << what;
}

// Brute force over all labellings of a small problem. For conflicting hard constraints the cost
// is compared lexicographically: (number of infinite terms paid, finite sum).
struct BruteForce {
  Capacity min_energy = kInf;
  int min_infinite_terms = std::numeric_limits<int>::max();
  Capacity min_finite_part = kInf;
  std::uint32_t smallest_optimal_source_set = 0;  // intersection of all optimal source sets
};

std::vector<bool> maskToLabels(std::uint32_t mask, int n) {
  std::vector<bool> x(n);
  for (int v = 0; v < n; ++v) x[v] = (mask >> v) & 1u;
  return x;
}

void lexicographicCost(const Problem& p, const std::vector<bool>& x, int* inf_terms,
                       Capacity* finite) {
  *inf_terms = 0;
  *finite = 0;
  auto pay = [&](Capacity c) {
    if (std::isinf(c)) {
      ++*inf_terms;
    } else {
      *finite += c;
    }
  };
  for (int v = 0; v < p.n; ++v) pay(x[v] ? p.ct[v] : p.cs[v]);
  for (const TestEdge& e : p.edges) {
    if (x[e.i] && !x[e.j]) pay(e.cap_ij);
    if (x[e.j] && !x[e.i]) pay(e.cap_ji);
  }
}

BruteForce bruteForce(const Problem& p) {
  BruteForce b;
  b.smallest_optimal_source_set = (p.n == 32) ? ~0u : ((1u << p.n) - 1);
  for (std::uint32_t mask = 0; mask < (1u << p.n); ++mask) {
    const std::vector<bool> x = maskToLabels(mask, p.n);
    const Capacity e = cutCapacity(p, x);
    if (e < b.min_energy) {
      b.min_energy = e;
      b.smallest_optimal_source_set = mask;
    } else if (e == b.min_energy) {
      b.smallest_optimal_source_set &= mask;
    }
    int inf_terms;
    Capacity finite;
    lexicographicCost(p, x, &inf_terms, &finite);
    if (inf_terms < b.min_infinite_terms ||
        (inf_terms == b.min_infinite_terms && finite < b.min_finite_part)) {
      b.min_infinite_terms = inf_terms;
      b.min_finite_part = finite;
    }
  }
  return b;
}

std::uint32_t labelsToMask(const std::vector<bool>& x) {
  std::uint32_t mask = 0;
  for (std::size_t v = 0; v < x.size(); ++v) mask |= static_cast<std::uint32_t>(x[v]) << v;
  return mask;
}

// ---------------------------------------------------------------------------------------------

// CLRS (2nd ed.) Fig. 26.1 with s and t as terminals and v1..v4 as nodes 0..3:
//   s→v1 16, s→v2 13, v1→v2 10, v2→v1 4, v1→v3 12, v3→v2 9, v2→v4 14, v4→v3 7, v3→t 20, v4→t 4.
// Flow 23: s→v1→v3→t carries 12, s→v2→v4→t 4, s→v2→v4→v3→t 7. The cut {s,v1,v2,v4} | {v3,t}
// costs v1→v3 12 + v4→v3 7 + v4→t 4 = 23, so 23 is maximal. In the residual graph s still
// reaches v1 (16-12), v2 (13-11) and v4 (14-11) but not v3: every arc into v3 is saturated and
// v3→v2 carries no flow that could be cancelled.
TEST(MaxFlowTest, ClrsExample) {
  MaxFlow mf(4);
  mf.setTerminalCapacities(0, 16, 0);
  mf.setTerminalCapacities(1, 13, 0);
  mf.setTerminalCapacities(2, 0, 20);
  mf.setTerminalCapacities(3, 0, 4);
  mf.addEdge(0, 1, 10, 4);
  mf.addEdge(0, 2, 12, 0);
  mf.addEdge(2, 1, 9, 0);
  mf.addEdge(1, 3, 14, 0);
  mf.addEdge(3, 2, 7, 0);
  EXPECT_EQ(mf.numEdges(), 5u);
  EXPECT_EQ(mf.solve(), 23);
  EXPECT_TRUE(mf.isSourceSide(0));
  EXPECT_TRUE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
  EXPECT_TRUE(mf.isSourceSide(3));
}

// Single nodes: the flow is min(cs, ct); the node is reachable from the source only if the
// source arc keeps residual capacity, i.e. cs > ct. A tie leaves both arcs saturated, so the node
// goes to the sink side, as does a node without any capacity.
TEST(MaxFlowTest, SingleNodes) {
  MaxFlow mf(4);
  mf.setTerminalCapacities(0, 3, 5);
  mf.setTerminalCapacities(1, 5, 3);
  mf.setTerminalCapacities(2, 4, 4);
  EXPECT_EQ(mf.solve(), 3 + 3 + 4);
  EXPECT_FALSE(mf.isSourceSide(0));
  EXPECT_TRUE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
  EXPECT_FALSE(mf.isSourceSide(3));
}

// Chain s→a (5), a→b (3, reverse 0), b→t (5): the middle arc is the bottleneck, flow 3. Then a is
// reachable through the leftover 2 on s→a, b is not.
TEST(MaxFlowTest, ChainBottleneck) {
  MaxFlow mf(2);
  mf.setTerminalCapacities(0, 5, 0);
  mf.setTerminalCapacities(1, 0, 5);
  mf.addEdge(0, 1, 3, 0);
  EXPECT_EQ(mf.solve(), 3);
  EXPECT_TRUE(mf.isSourceSide(0));
  EXPECT_FALSE(mf.isSourceSide(1));
}

// Diamond: s→0 (10), 0→1 2, 0→2 2, 1→3 2, 2→3 2, 1↔2 1 both ways, 3→t 10. The cut {0} | {1,2,3}
// costs 2 + 2 = 4 and the paths 0→1→3, 0→2→3 carry 2 each, so the flow is 4. Only node 0 stays
// reachable (s→0 keeps 6); both arcs leaving it are saturated.
TEST(MaxFlowTest, Diamond) {
  MaxFlow mf(4);
  mf.setTerminalCapacities(0, 10, 0);
  mf.setTerminalCapacities(3, 0, 10);
  mf.addEdge(0, 1, 2, 0);
  mf.addEdge(0, 2, 2, 0);
  mf.addEdge(1, 3, 2, 0);
  mf.addEdge(2, 3, 2, 0);
  mf.addEdge(1, 2, 1, 1);
  EXPECT_EQ(mf.solve(), 4);
  EXPECT_TRUE(mf.isSourceSide(0));
  EXPECT_FALSE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
  EXPECT_FALSE(mf.isSourceSide(3));
}

TEST(MaxFlowTest, EmptyAndEdgelessGraphs) {
  MaxFlow empty(0);
  EXPECT_EQ(empty.solve(), 0);
  MaxFlow def;
  EXPECT_EQ(def.numNodes(), 0);
  EXPECT_EQ(def.solve(), 0);

  // Zero-capacity edges and a node without edges change nothing.
  MaxFlow mf(3);
  mf.addEdge(0, 1, 0, 0);
  mf.setTerminalCapacities(0, 2, 0);
  mf.setTerminalCapacities(1, 0, 2);
  EXPECT_EQ(mf.solve(), 0);
  EXPECT_TRUE(mf.isSourceSide(0));
  EXPECT_FALSE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
}

// Random graphs against Boost's BK; the returned labelling must be a cut of the same capacity.
TEST(MaxFlowTest, RandomGraphsMatchBoost) {
  Rng rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 200)(rng);
    const double density = std::uniform_real_distribution<double>(0.5, 3.0)(rng);
    const Problem p = randomProblem(rng, n, density, /*integer_only=*/trial % 3 == 0);
    MaxFlow mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(flow, boostMaxFlow(p), "flow vs boost");
    expectNear(cutCapacity(p, labels(mf)), flow, "cut capacity vs flow");
  }
}

// Larger and denser graphs exercise long tree paths and many orphans.
TEST(MaxFlowTest, LargerRandomGraphsMatchBoost) {
  Rng rng(777);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = std::uniform_int_distribution<int>(1000, 5000)(rng);
    const Problem p = randomProblem(rng, n, 1.5 + trial % 3, trial % 2 == 0);
    MaxFlow mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(flow, boostMaxFlow(p), "flow vs boost");
    expectNear(cutCapacity(p, labels(mf)), flow, "cut capacity vs flow");
  }
}

// The energy E(x) = sum [x_i=0] cs_i + [x_i=1] ct_i + sum [x_i=1,x_j=0] c_ij + [x_i=0,x_j=1] c_ji
// (x_i = 1: source side) is the cut capacity; its minimum over all 2^n labellings is the max flow
// and the solver's labelling attains it. With integer capacities (exact arithmetic) the labelling
// must also be the smallest optimal source set, which is what "reachable from the source" means.
TEST(MaxFlowTest, BruteForceMinimumEnergy) {
  Rng rng(4242);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 12)(rng);
    const bool integer_only = trial % 2 == 0;
    const Problem p =
        randomProblem(rng, n, std::uniform_real_distribution<double>(0.5, 3)(rng), integer_only);
    MaxFlow mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    const BruteForce b = bruteForce(p);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(flow, b.min_energy, "flow vs brute-force minimum");
    const std::vector<bool> x = labels(mf);
    expectNear(cutCapacity(p, x), b.min_energy, "energy of solver labelling");
    if (integer_only) {
      EXPECT_EQ(labelsToMask(x), b.smallest_optimal_source_set);
    }
  }
}

// Refinement-loop style re-solves: change terminal capacities of random nodes (also pinning to
// the sink with +inf, releasing pins, pinning to the source) and compare with a fresh solver.
void checkResolve(bool integer_only, std::uint64_t seed, int trials) {
  Rng rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 150)(rng);
    Problem p =
        randomProblem(rng, n, std::uniform_real_distribution<double>(1, 2.5)(rng), integer_only);
    MaxFlow incremental;
    load(p, incremental);
    incremental.solve();
    for (int round = 0; round < 6; ++round) {
      const int changes = std::uniform_int_distribution<int>(1, std::max(1, n / 3))(rng);
      for (int k = 0; k < changes; ++k) {
        const int v = std::uniform_int_distribution<int>(0, n - 1)(rng);
        const double r = std::uniform_real_distribution<double>(0, 1)(rng);
        if (r < 0.25) {
          p.cs[v] = 0;
          p.ct[v] = kInf;  // pinned to background
        } else if (r < 0.35) {
          p.cs[v] = kInf;
          p.ct[v] = randomCapacity(rng, integer_only);  // pinned to foreground
        } else if (r < 0.45) {
          p.ct[v] = kInf;
          p.cs[v] = randomCapacity(rng, integer_only);
        } else {
          p.cs[v] = randomCapacity(rng, integer_only);
          p.ct[v] = randomCapacity(rng, integer_only);
        }
        incremental.setTerminalCapacities(v, p.cs[v], p.ct[v]);
      }
      const Capacity flow = incremental.solve();
      EXPECT_TRUE(incremental.lastSolveReused());
      MaxFlow fresh;
      load(p, fresh);
      const Capacity fresh_flow = fresh.solve();
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " round " << round);
      ASSERT_TRUE(std::isfinite(fresh_flow));
      expectNear(flow, fresh_flow, "re-solved flow vs fresh");
      expectNear(cutCapacity(p, labels(incremental)), flow, "cut capacity after re-solve");
      if (integer_only) {
        // The smallest optimal source set is unique, so even the labels must agree.
        EXPECT_EQ(labels(incremental), labels(fresh));
      }
      for (int v = 0; v < n; ++v) {
        if (p.ct[v] == kInf) {
          EXPECT_FALSE(incremental.isSourceSide(v)) << v;
        }
        if (p.cs[v] == kInf) {
          EXPECT_TRUE(incremental.isSourceSide(v)) << v;
        }
      }
    }
  }
}

TEST(MaxFlowTest, ResolveAfterTerminalChangesReal) {
  checkResolve(false, 99, 120);
}
TEST(MaxFlowTest, ResolveAfterTerminalChangesInteger) {
  checkResolve(true, 100, 120);
}

// Reuse must agree with solving from scratch, and re-solving without changes is a no-op.
TEST(MaxFlowTest, ReuseMatchesFromScratchAndIdempotent) {
  Rng rng(5);
  Problem p = randomProblem(rng, 400, 1.5, true);
  MaxFlow reuse;
  MaxFlow scratch;
  load(p, reuse);
  load(p, scratch);
  scratch.setReuse(false);
  const Capacity first = reuse.solve();
  EXPECT_EQ(reuse.solve(), first);
  EXPECT_TRUE(reuse.lastSolveReused());
  EXPECT_EQ(scratch.solve(), first);
  for (int round = 0; round < 5; ++round) {
    for (int v = 0; v < p.n; v += 3) {
      p.cs[v] = randomCapacity(rng, true);
      p.ct[v] = randomCapacity(rng, true);
      reuse.setTerminalCapacities(v, p.cs[v], p.ct[v]);
      scratch.setTerminalCapacities(v, p.cs[v], p.ct[v]);
    }
    EXPECT_EQ(reuse.solve(), scratch.solve());
    EXPECT_FALSE(scratch.lastSolveReused());
    EXPECT_EQ(labels(reuse), labels(scratch));
  }
  // Adding an edge invalidates the residual graph: the next solve restarts.
  reuse.addEdge(0, 1, 3, 3);
  scratch.addEdge(0, 1, 3, 3);
  EXPECT_EQ(reuse.solve(), scratch.solve());
  EXPECT_FALSE(reuse.lastSolveReused());
  EXPECT_EQ(labels(reuse), labels(scratch));
}

// Hard constraints: with +inf to one terminal a node can only lie on that terminal's side.
TEST(MaxFlowTest, InfiniteTerminalCapacities) {
  // Chain 0-1-2-3 with unit edges; 0 hard source, 3 hard sink; 1 pays 0.5 on the source side
  // (ct 0.5), 2 pays 0.5 on the sink side (cs 0.5). Every labelling cuts at least one chain edge.
  // {0} | {1,2,3}: edge 0-1 + cs_2 = 1.5; {0,1,2} | {3}: ct_1 + edge 2-3 = 1.5;
  // {0,1} | {2,3}: ct_1 + edge 1-2 + cs_2 = 2; the others cut more edges. Minimum 1.5, and the
  // smallest optimal source set is {0}.
  MaxFlow mf(4);
  mf.addEdge(0, 1, 1, 1);
  mf.addEdge(1, 2, 1, 1);
  mf.addEdge(2, 3, 1, 1);
  mf.setTerminalCapacities(0, kInf, 0);
  mf.setTerminalCapacities(1, 0, 0.5);
  mf.setTerminalCapacities(2, 0.5, 0);
  mf.setTerminalCapacities(3, 0, kInf);
  EXPECT_EQ(mf.solve(), 1.5);
  EXPECT_TRUE(mf.isSourceSide(0));
  EXPECT_FALSE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
  EXPECT_FALSE(mf.isSourceSide(3));

  // Random small graphs with hard nodes and some infinite edges but no all-infinite path:
  // infinite edges only join hard-source nodes to free nodes in the source direction, so every
  // infinite path ends at a node with finite sink capacity.
  Rng rng(31337);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 12)(rng);
    Problem p = randomProblem(rng, n, 2.0, trial % 2 == 0);
    std::vector<int> kind(n, 0);  // 1 hard source, 2 hard sink
    for (int v = 0; v < n; ++v) {
      const double r = std::uniform_real_distribution<double>(0, 1)(rng);
      if (r < 0.2) {
        kind[v] = 1;
        p.cs[v] = kInf;
      } else if (r < 0.4) {
        kind[v] = 2;
        p.ct[v] = kInf;
      }
    }
    for (TestEdge& e : p.edges) {
      if (kind[e.i] == 1 && kind[e.j] == 0 && std::uniform_int_distribution<int>(0, 2)(rng) == 0) {
        e.cap_ij = kInf;
      }
    }
    MaxFlow solver;
    load(p, solver);
    const Capacity flow = solver.solve();
    const BruteForce b = bruteForce(p);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    ASSERT_TRUE(std::isfinite(b.min_energy));
    expectNear(flow, b.min_energy, "flow vs brute force");
    const std::vector<bool> x = labels(solver);
    expectNear(cutCapacity(p, x), flow, "cut capacity");
    for (int v = 0; v < n; ++v) {
      if (kind[v] == 1) {
        EXPECT_TRUE(x[v]) << v;
      }
      if (kind[v] == 2) {
        EXPECT_FALSE(x[v]) << v;
      }
    }
  }
}

// Contradicting hard constraints: +inf flow, and a labelling that violates the fewest hard
// constraints and then minimises the finite cost.
TEST(MaxFlowTest, ConflictingHardConstraints) {
  {
    // One node demanded by both terminals, plus an ordinary neighbour that prefers the source.
    MaxFlow mf(2);
    mf.setTerminalCapacities(0, kInf, kInf);
    mf.setTerminalCapacities(1, 3, 1);
    mf.addEdge(0, 1, 1, 1);
    EXPECT_EQ(mf.solve(), kInf);
    EXPECT_TRUE(mf.isSourceSide(1));
    // Releasing the conflict brings back a finite flow (from scratch, infinity left no state):
    // node 0 must go to the source; node 1 pays ct 1 on the source side or cs 3 + edge 1 on the
    // sink side -> flow 1.
    mf.setTerminalCapacities(0, kInf, 0);
    EXPECT_EQ(mf.solve(), 1);
    EXPECT_FALSE(mf.lastSolveReused());
    EXPECT_TRUE(mf.isSourceSide(0));
    EXPECT_TRUE(mf.isSourceSide(1));
    // A conflict introduced between solves is detected on the reuse path too.
    mf.setTerminalCapacities(1, kInf, kInf);
    EXPECT_EQ(mf.solve(), kInf);
  }
  {
    // An all-infinite path s→0→1→t through an infinite edge.
    MaxFlow mf(3);
    mf.setTerminalCapacities(0, kInf, 0);
    mf.setTerminalCapacities(1, 0, kInf);
    mf.setTerminalCapacities(2, 2, 0);
    mf.addEdge(0, 1, kInf, 0);
    mf.addEdge(1, 2, 0, 1);
    EXPECT_EQ(mf.solve(), kInf);
    EXPECT_TRUE(mf.isSourceSide(2));
  }
  Rng rng(2718);
  int conflicts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 10)(rng);
    Problem p = randomProblem(rng, n, 2.0, true);
    for (int v = 0; v < n; ++v) {
      const int r = std::uniform_int_distribution<int>(0, 9)(rng);
      if (r == 0) p.cs[v] = kInf;
      if (r == 1) p.ct[v] = kInf;
      if (r == 2) p.cs[v] = p.ct[v] = kInf;
    }
    for (TestEdge& e : p.edges) {
      if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) e.cap_ij = kInf;
    }
    MaxFlow mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    const BruteForce b = bruteForce(p);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    const std::vector<bool> x = labels(mf);
    if (std::isinf(b.min_energy)) {
      ++conflicts;
      EXPECT_EQ(flow, kInf);
      int inf_terms;
      Capacity finite;
      lexicographicCost(p, x, &inf_terms, &finite);
      EXPECT_EQ(inf_terms, b.min_infinite_terms);
      expectNear(finite, b.min_finite_part, "finite part of conflicting cut");
    } else {
      expectNear(flow, b.min_energy, "flow vs brute force");
      expectNear(cutCapacity(p, x), flow, "cut capacity");
    }
  }
  EXPECT_GT(conflicts, 30);  // the generator must actually produce conflicts
}

TEST(MaxFlowTest, BadInputThrows) {
  MaxFlow mf(3);
  EXPECT_THROW(mf.addEdge(0, 3, 1, 1), std::invalid_argument);
  EXPECT_THROW(mf.addEdge(-1, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(mf.addEdge(1, 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(mf.addEdge(0, 1, -1, 1), std::invalid_argument);
  EXPECT_THROW(mf.addEdge(0, 1, 1, -0.5), std::invalid_argument);
  EXPECT_THROW(mf.addEdge(0, 1, std::nan(""), 1), std::invalid_argument);
  EXPECT_THROW(mf.setTerminalCapacities(3, 1, 1), std::invalid_argument);
  EXPECT_THROW(mf.setTerminalCapacities(-1, 1, 1), std::invalid_argument);
  EXPECT_THROW(mf.setTerminalCapacities(0, -1, 1), std::invalid_argument);
  EXPECT_THROW(mf.setTerminalCapacities(0, 1, std::nan("")), std::invalid_argument);
  EXPECT_THROW(mf.isSourceSide(0), std::logic_error);  // before solve()
  EXPECT_THROW(MaxFlow(-1), std::invalid_argument);
  EXPECT_EQ(mf.numEdges(), 0u);  // failed calls add nothing
  mf.solve();
  EXPECT_THROW(mf.isSourceSide(3), std::invalid_argument);
  EXPECT_NO_THROW(mf.addEdge(0, 1, 0, kInf));
}

// Same calls → bit-identical flow and labels, also across re-solves; the order of terminal
// changes within one batch does not matter either.
TEST(MaxFlowTest, Deterministic) {
  Rng rng(8080);
  for (int trial = 0; trial < 20; ++trial) {
    const Problem p = randomProblem(rng, 2000, 1.5, false);
    MaxFlow a;
    MaxFlow b;
    load(p, a);
    load(p, b);
    EXPECT_EQ(a.solve(), b.solve());
    EXPECT_EQ(labels(a), labels(b));

    std::vector<int> changed;
    for (int v = 0; v < p.n; v += 7) changed.push_back(v);
    std::vector<Capacity> cs(p.n), ct(p.n);
    for (int v : changed) {
      cs[v] = randomCapacity(rng, false);
      ct[v] = v % 3 == 0 ? kInf : randomCapacity(rng, false);
    }
    for (int v : changed) a.setTerminalCapacities(v, cs[v], ct[v]);
    std::reverse(changed.begin(), changed.end());
    for (int v : changed) b.setTerminalCapacities(v, cs[v], ct[v]);
    EXPECT_EQ(a.solve(), b.solve());
    EXPECT_EQ(labels(a), labels(b));
  }
}

}  // namespace
}  // namespace grabcut3d

namespace grabcut3d {
namespace {

// The warm start is a reparametrisation: with any forest and order, the flow and (for integer
// capacities, where no rounding can tip a tie) the cut are those of the cold solve.
TEST(MaxFlowTest, WarmStartChangesNeitherFlowNorCut) {
  Rng rng(777);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 150)(rng);
    const bool integer_only = trial % 2 == 0;
    const Problem p = randomProblem(rng, n, 2.0, integer_only);
    MaxFlow cold;
    load(p, cold);
    const Capacity cold_flow = cold.solve();
    // A random forest along the graph's edges: each node pushes to a random earlier neighbour.
    std::vector<int> downhill(n, -1), order(n);
    for (const TestEdge& e : p.edges) {
      const int later = std::max(e.i, e.j), earlier = std::min(e.i, e.j);
      if (downhill[later] < 0 || std::bernoulli_distribution(0.5)(rng)) downhill[later] = earlier;
    }
    for (int v = 0; v < n; ++v) order[v] = n - 1 - v;  // every node before its target
    MaxFlow warm;
    load(p, warm);
    warm.setWarmStart(order, downhill);
    const Capacity warm_flow = warm.solve();
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(warm_flow, cold_flow, "warm vs cold flow");
    expectNear(cutCapacity(p, labels(warm)), warm_flow, "cut capacity vs flow");
    if (integer_only) {
      EXPECT_EQ(labels(warm), labels(cold));
    }
  }
  MaxFlow mf(3);
  EXPECT_THROW(mf.setWarmStart({0}, {1}), std::invalid_argument);  // one target per node
  EXPECT_THROW(mf.setWarmStart({0}, {5, -1, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace grabcut3d
