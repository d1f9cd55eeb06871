// The max-flow solvers beside MaxFlow (BK), checked alike (a typed suite, so that another solver
// is one more type): IbfsMaxFlow and HpfMaxFlow against Boost, brute force and MaxFlow's labels.
// Cancellation is checked for every solver, MaxFlow included.
#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/hpf_max_flow.h"
#include "grabcut3d/algorithm/ibfs_max_flow.h"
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
#include <boost/graph/push_relabel_max_flow.hpp>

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

template <typename Solver>
void load(const Problem& p, Solver& mf) {
  mf.reset(p.n);
  mf.reserveEdges(p.edges.size());
  for (const TestEdge& e : p.edges) mf.addEdge(e.i, e.j, e.cap_ij, e.cap_ji);
  for (int v = 0; v < p.n; ++v) mf.setTerminalCapacities(v, p.cs[v], p.ct[v]);
}

template <typename Solver>
std::vector<bool> labels(const Solver& mf) {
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

// Reference solvers: Boost.Graph's BK or push-relabel on an explicit graph with source n and
// sink n + 1. Every arc gets its own zero-capacity reverse arc, the simplest layout Boost
// documents.
enum class Boost { kBoykovKolmogorov, kPushRelabel };
Capacity boostMaxFlow(const Problem& p, Boost algorithm) {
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
  if (algorithm == Boost::kPushRelabel) {
    return boost::push_relabel_max_flow(
        g, s, t, boost::get(&EdgeProps::capacity, g), boost::get(&EdgeProps::residual, g),
        boost::get(&EdgeProps::reverse, g), boost::get(boost::vertex_index, g));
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

// A surface-like grid (each node joined to its right and lower neighbour), with the pipeline's
// shape of terminal capacities: weak supply everywhere, sink capacity on the border only, and a
// few strong sources and sinks inside. `integer_only` keeps every sum exact.
Problem gridProblem(Rng& rng, int width, int height, bool integer_only) {
  Problem p;
  p.n = width * height;
  p.cs.assign(p.n, 0);
  p.ct.assign(p.n, 0);
  auto id = [width](int x, int y) { return y * width + x; };
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto cap = [&](double scale) {
    return integer_only ? std::floor(scale * 4 * u(rng)) : scale * u(rng);
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int v = id(x, y);
      p.cs[v] = cap(1.0);
      if (x == 0 || y == 0 || x == width - 1 || y == height - 1) p.ct[v] = cap(8.0);
      if (u(rng) < 0.01) p.cs[v] += cap(50.0);
      if (u(rng) < 0.01) p.ct[v] += cap(50.0);
      if (x + 1 < width) {
        const Capacity c = cap(6.0);
        p.edges.push_back({v, id(x + 1, y), c, c});
      }
      if (y + 1 < height) {
        const Capacity c = cap(6.0);
        p.edges.push_back({v, id(x, y + 1), c, c});
      }
    }
  }
  return p;
}

// ---------------------------------------------------------------------------------------------

template <typename Solver>
class MaxFlowSolverTest : public ::testing::Test {};
using Solvers = ::testing::Types<IbfsMaxFlow, HpfMaxFlow>;
TYPED_TEST_SUITE(MaxFlowSolverTest, Solvers);

// CLRS (2nd ed.) Fig. 26.1, as in test_max_flow.cpp: flow 23, {v1, v2, v4} stay reachable.
TYPED_TEST(MaxFlowSolverTest, ClrsExample) {
  TypeParam mf(4);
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
  EXPECT_EQ(mf.flow(), 23);
  EXPECT_TRUE(mf.isSourceSide(0));
  EXPECT_TRUE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
  EXPECT_TRUE(mf.isSourceSide(3));
}

// A node is on the source side only if cs > ct; ties and isolated nodes go to the sink side.
TYPED_TEST(MaxFlowSolverTest, SingleNodesAndEmptyGraphs) {
  TypeParam mf(4);
  mf.setTerminalCapacities(0, 3, 5);
  mf.setTerminalCapacities(1, 5, 3);
  mf.setTerminalCapacities(2, 4, 4);
  EXPECT_EQ(mf.solve(), 3 + 3 + 4);
  EXPECT_FALSE(mf.isSourceSide(0));
  EXPECT_TRUE(mf.isSourceSide(1));
  EXPECT_FALSE(mf.isSourceSide(2));
  EXPECT_FALSE(mf.isSourceSide(3));
  TypeParam empty(0);
  EXPECT_EQ(empty.solve(), 0);
  TypeParam def;
  EXPECT_EQ(def.numNodes(), 0);
  EXPECT_EQ(def.solve(), 0);
}

// A long chain with the supply at one end and the sink at the other: one augmenting path
// through every node, the bottleneck in the middle.
TYPED_TEST(MaxFlowSolverTest, LongChain) {
  const int n = 1000;
  TypeParam mf(n);
  for (int v = 0; v + 1 < n; ++v) mf.addEdge(v, v + 1, v == n / 2 ? 2 : 5, 0);
  mf.setTerminalCapacities(0, 7, 0);
  mf.setTerminalCapacities(n - 1, 0, 9);
  EXPECT_EQ(mf.solve(), 2);
  for (int v = 0; v < n; ++v) EXPECT_EQ(mf.isSourceSide(v), v <= n / 2) << v;
}

// Flow values against Boost's BK and push-relabel on random graphs of every density.
TYPED_TEST(MaxFlowSolverTest, RandomGraphsMatchBoost) {
  Rng rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 200)(rng);
    const double density = std::uniform_real_distribution<double>(0.5, 3.0)(rng);
    const Problem p = randomProblem(rng, n, density, /*integer_only=*/trial % 3 == 0);
    TypeParam mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(flow, boostMaxFlow(p, Boost::kBoykovKolmogorov), "flow vs boost BK");
    expectNear(flow, boostMaxFlow(p, Boost::kPushRelabel), "flow vs boost push-relabel");
    expectNear(cutCapacity(p, labels(mf)), flow, "cut capacity vs flow");
  }
}

TYPED_TEST(MaxFlowSolverTest, LargerRandomGraphsMatchBoost) {
  Rng rng(777);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = std::uniform_int_distribution<int>(1000, 5000)(rng);
    const Problem p = randomProblem(rng, n, 1.5 + trial % 3, trial % 2 == 0);
    TypeParam mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(flow, boostMaxFlow(p, Boost::kPushRelabel), "flow vs boost push-relabel");
    expectNear(cutCapacity(p, labels(mf)), flow, "cut capacity vs flow");
  }
}

// Brute force over all labellings: the flow is the minimum energy, and with integer capacities
// the labelling is the smallest optimal source set.
TYPED_TEST(MaxFlowSolverTest, BruteForceSmallestMinimumCut) {
  Rng rng(4242);
  int nontrivial = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 12)(rng);
    const bool integer_only = trial % 2 == 0;
    const Problem p =
        randomProblem(rng, n, std::uniform_real_distribution<double>(0.5, 3)(rng), integer_only);
    TypeParam mf;
    load(p, mf);
    const Capacity flow = mf.solve();
    const BruteForce b = bruteForce(p);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << n);
    expectNear(flow, b.min_energy, "flow vs brute-force minimum");
    const std::vector<bool> x = labels(mf);
    expectNear(cutCapacity(p, x), b.min_energy, "energy of solver labelling");
    if (integer_only) {
      EXPECT_EQ(labelsToMask(x), b.smallest_optimal_source_set);
      nontrivial += b.smallest_optimal_source_set != 0;
    }
  }
  EXPECT_GT(nontrivial, 50);
}

// Node for node the labels of MaxFlow (BK): random graphs and pipeline-shaped grids with integer
// capacities, where the smallest minimum source set is unique.
TYPED_TEST(MaxFlowSolverTest, LabelsEqualBoykovKolmogorov) {
  Rng rng(2024);
  for (int trial = 0; trial < 60; ++trial) {
    const bool grid = trial % 2 == 0;
    const Problem p = grid ? gridProblem(rng, 5 + trial, 3 + 2 * trial, true)
                           : randomProblem(rng, 50 + 40 * trial, 1.2 + 0.05 * trial, true);
    TypeParam ibfs;
    MaxFlow bk;
    load(p, ibfs);
    load(p, bk);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_EQ(ibfs.solve(), bk.solve());
    EXPECT_EQ(labels(ibfs), labels(bk));
  }
  // Real capacities on big grids: the same flow to rounding, cuts of the same capacity.
  for (int trial = 0; trial < 4; ++trial) {
    const Problem p = gridProblem(rng, 150 + 50 * trial, 120, false);
    TypeParam ibfs;
    MaxFlow bk;
    load(p, ibfs);
    load(p, bk);
    const Capacity flow = ibfs.solve();
    expectNear(flow, bk.solve(), "grid flow vs BK");
    expectNear(cutCapacity(p, labels(ibfs)), cutCapacity(p, labels(bk)), "grid cut vs BK");
    expectNear(cutCapacity(p, labels(ibfs)), flow, "grid cut vs flow");
  }
}

// Hard constraints: the brute-force minimum, the pinned nodes on their side, and BK's labels.
TYPED_TEST(MaxFlowSolverTest, InfiniteTerminalCapacities) {
  TypeParam chain(4);
  chain.addEdge(0, 1, 1, 1);
  chain.addEdge(1, 2, 1, 1);
  chain.addEdge(2, 3, 1, 1);
  chain.setTerminalCapacities(0, kInf, 0);
  chain.setTerminalCapacities(1, 0, 0.5);
  chain.setTerminalCapacities(2, 0.5, 0);
  chain.setTerminalCapacities(3, 0, kInf);
  EXPECT_EQ(chain.solve(), 1.5);
  EXPECT_TRUE(chain.isSourceSide(0));
  EXPECT_FALSE(chain.isSourceSide(1));
  EXPECT_FALSE(chain.isSourceSide(2));
  EXPECT_FALSE(chain.isSourceSide(3));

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
    TypeParam solver;
    MaxFlow bk;
    load(p, solver);
    load(p, bk);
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
    bk.solve();
    if (trial % 2 == 0) {
      EXPECT_EQ(x, labels(bk));
    }
  }
}

// Contradicting hard constraints: +inf, and the labelling that violates the fewest of them and
// then has the least finite cost (as MaxFlow).
TYPED_TEST(MaxFlowSolverTest, ConflictingHardConstraints) {
  {
    TypeParam mf(2);
    mf.setTerminalCapacities(0, kInf, kInf);
    mf.setTerminalCapacities(1, 3, 1);
    mf.addEdge(0, 1, 1, 1);
    EXPECT_EQ(mf.solve(), kInf);
    EXPECT_TRUE(mf.isSourceSide(1));
    mf.setTerminalCapacities(0, kInf, 0);
    EXPECT_EQ(mf.solve(), 1);
    EXPECT_TRUE(mf.isSourceSide(0));
    EXPECT_TRUE(mf.isSourceSide(1));
  }
  {
    // An all-infinite path s→0→1→t through an infinite edge.
    TypeParam mf(3);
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
    TypeParam mf;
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
  EXPECT_GT(conflicts, 30);
}

// The refinement loop's use: new terminal capacities between solves (pins included) give what a
// fresh solver gives, to the bit.
TYPED_TEST(MaxFlowSolverTest, ResolveAfterTerminalChangesEqualsFreshSolve) {
  Rng rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const bool integer_only = trial % 2 == 0;
    const int n = std::uniform_int_distribution<int>(2, 150)(rng);
    Problem p =
        randomProblem(rng, n, std::uniform_real_distribution<double>(1, 2.5)(rng), integer_only);
    TypeParam again;
    load(p, again);
    again.solve();
    for (int round = 0; round < 4; ++round) {
      for (int k = 0, changes = std::uniform_int_distribution<int>(1, n)(rng); k < changes; ++k) {
        const int v = std::uniform_int_distribution<int>(0, n - 1)(rng);
        const double r = std::uniform_real_distribution<double>(0, 1)(rng);
        p.cs[v] = r < 0.25 ? 0 : (r < 0.35 ? kInf : randomCapacity(rng, integer_only));
        p.ct[v] = r < 0.25 ? kInf : randomCapacity(rng, integer_only);
        again.setTerminalCapacities(v, p.cs[v], p.ct[v]);
      }
      TypeParam fresh;
      load(p, fresh);
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " round " << round);
      EXPECT_EQ(again.solve(), fresh.solve());
      EXPECT_EQ(labels(again), labels(fresh));
      for (int v = 0; v < n; ++v) {
        if (p.ct[v] == kInf) {
          EXPECT_FALSE(again.isSourceSide(v)) << v;
        }
        if (p.cs[v] == kInf) {
          EXPECT_TRUE(again.isSourceSide(v)) << v;
        }
      }
    }
  }
}

TYPED_TEST(MaxFlowSolverTest, Deterministic) {
  Rng rng(8080);
  for (int trial = 0; trial < 10; ++trial) {
    const Problem p =
        trial % 2 ? randomProblem(rng, 2000, 1.5, false) : gridProblem(rng, 60, 40 + trial, false);
    TypeParam a;
    TypeParam b;
    load(p, a);
    load(p, b);
    const Capacity flow = a.solve();
    EXPECT_EQ(flow, b.solve());
    EXPECT_EQ(labels(a), labels(b));
    EXPECT_EQ(a.solve(), flow);  // solving again changes nothing
    EXPECT_EQ(labels(a), labels(b));
  }
}

TYPED_TEST(MaxFlowSolverTest, BadInputThrows) {
  TypeParam mf(3);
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
  EXPECT_THROW(TypeParam(-1), std::invalid_argument);
  EXPECT_EQ(mf.numEdges(), 0u);  // failed calls add nothing
  mf.solve();
  EXPECT_THROW(mf.isSourceSide(3), std::invalid_argument);
  EXPECT_NO_THROW(mf.addEdge(0, 1, 0, kInf));
}

// The warm start is a reparametrisation: with any forest and order, the flow and (for integer
// capacities) the labels are those of the cold solve, and MaxFlow's with the same hint.
TYPED_TEST(MaxFlowSolverTest, WarmStartChangesNeitherFlowNorCut) {
  Rng rng(777);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(2, 150)(rng);
    const bool integer_only = trial % 2 == 0;
    const Problem p = trial % 4 < 2 ? randomProblem(rng, n, 2.0, integer_only)
                                    : gridProblem(rng, 4 + n % 9, 3 + n % 7, integer_only);
    TypeParam cold;
    load(p, cold);
    const Capacity cold_flow = cold.solve();
    std::vector<int> downhill(p.n, -1), order(p.n);
    for (const TestEdge& e : p.edges) {
      const int later = std::max(e.i, e.j), earlier = std::min(e.i, e.j);
      if (downhill[later] < 0 || std::bernoulli_distribution(0.5)(rng)) downhill[later] = earlier;
    }
    for (int v = 0; v < p.n; ++v) order[v] = p.n - 1 - v;  // every node before its target
    TypeParam warm;
    MaxFlow bk;
    load(p, warm);
    load(p, bk);
    warm.setWarmStart(order, downhill);
    bk.setWarmStart(order, downhill);
    const Capacity warm_flow = warm.solve();
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " n " << p.n);
    expectNear(warm_flow, cold_flow, "warm vs cold flow");
    expectNear(warm_flow, bk.solve(), "warm vs BK warm flow");
    expectNear(cutCapacity(p, labels(warm)), warm_flow, "cut capacity vs flow");
    if (integer_only) {
      EXPECT_EQ(labels(warm), labels(cold));
      EXPECT_EQ(labels(warm), labels(bk));
    }
  }
  TypeParam mf(3);
  EXPECT_THROW(mf.setWarmStart({0}, {1}), std::invalid_argument);  // one target per node
  EXPECT_THROW(mf.setWarmStart({0}, {5, -1, -1}), std::invalid_argument);
  EXPECT_THROW(mf.setWarmStart({3}, {-1, -1, -1}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------

// Cancellation, for every solver: a set token stops solve() inside its search (the first poll
// reads the token) with Cancelled, and leaves no cut to read; with a fresh token the same
// solver then gives a fresh solver's flow and cut, to the bit. The cancelled solve is a re-solve
// after new terminal capacities, so MaxFlow must not reuse the trees it left half-grown.
template <typename Solver>
class CancelledSolveTest : public ::testing::Test {};
using AllSolvers = ::testing::Types<MaxFlow, IbfsMaxFlow, HpfMaxFlow>;
TYPED_TEST_SUITE(CancelledSolveTest, AllSolvers);

TYPED_TEST(CancelledSolveTest, ASetTokenStopsTheSolveAndTheNextSolveIsAFreshOne) {
  Rng rng(1818);
  for (int trial = 0; trial < 6; ++trial) {
    Problem p = trial % 2 ? randomProblem(rng, 3000, 2.0, false) : gridProblem(rng, 70, 50, false);
    TypeParam solver;
    load(p, solver);
    solver.solve();
    for (int v = 0; v < p.n; v += 3) {
      p.cs[v] = randomCapacity(rng, false);
      p.ct[v] = randomCapacity(rng, false);
      solver.setTerminalCapacities(v, p.cs[v], p.ct[v]);
    }
    const CancelToken token;
    token.cancel();
    solver.setCancelToken(token);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_THROW(solver.solve(), Cancelled);
    EXPECT_THROW(solver.isSourceSide(0), std::logic_error);

    solver.setCancelToken(CancelToken());
    TypeParam fresh;
    load(p, fresh);
    EXPECT_EQ(solver.solve(), fresh.solve());
    EXPECT_EQ(labels(solver), labels(fresh));
  }
}

}  // namespace
}  // namespace grabcut3d
