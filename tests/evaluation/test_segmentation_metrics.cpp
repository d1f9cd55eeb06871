#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/consistency_error.h"
#include "grabcut3d/evaluation/contingency_table.h"
#include "grabcut3d/evaluation/cut_discrepancy.h"
#include "grabcut3d/evaluation/hamming_distance.h"
#include "grabcut3d/evaluation/rand_index.h"
#include "grabcut3d/evaluation/segmentation_comparison.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

using Labels = std::vector<std::int32_t>;

const Labels kA = {0, 0, 1, 1};
const Labels kB = {0, 0, 0, 1};
const Labels kOne = {0, 0, 0, 0};

// The same partition under other label values: 0 -> 7, 1 -> -3, ...
Labels permuted(const Labels& labels) {
  Labels out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) out[i] = 7 - 10 * labels[i];
  return out;
}

Labels randomLabels(std::size_t n, int segments, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, segments - 1);
  Labels labels(n);
  for (auto& l : labels) l = pick(rng);
  return labels;
}

// The Rand index by its definition: every pair.
double bruteForceRandIndex(const Labels& a, const Labels& b) {
  double agree = 0, pairs = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      agree += (a[i] == a[j]) == (b[i] == b[j]), ++pairs;
  return agree / pairs;
}

TEST(ContingencyTable, HandComputedCells) {
  const ContingencyTable t = contingencyTable({0, 0, 1, 1}, {5, 5, 5, 7}, {1, 2, 3, 4});
  ASSERT_EQ(t.cells.size(), 3u);
  EXPECT_EQ(t.cells[0].row, 0);
  EXPECT_EQ(t.cells[0].column, 0);
  EXPECT_DOUBLE_EQ(t.cells[0].weight, 3.0);
  EXPECT_EQ(t.cells[1].row, 1);
  EXPECT_EQ(t.cells[1].column, 0);
  EXPECT_DOUBLE_EQ(t.cells[1].weight, 3.0);
  EXPECT_DOUBLE_EQ(t.cells[2].weight, 4.0);
  EXPECT_DOUBLE_EQ(t.column_sums[0], 6.0);
  EXPECT_DOUBLE_EQ(t.total, 10.0);
  EXPECT_THROW(contingencyTable({0, 1}, {0}), Error);
  EXPECT_THROW(contingencyTable({0, 1}, {0, 1}, {1.0, -1.0}), Error);
}

TEST(RandIndex, HandComputedCase) {
  // Pairs agree on (0,1), (0,3), (1,3): 3 of 6.
  EXPECT_DOUBLE_EQ(randIndex(kA, kB), 0.5);
  // Against one segment, only the pairs A keeps together agree: 2 of 6.
  EXPECT_DOUBLE_EQ(randIndex(kA, kOne), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(samePairFraction(kA), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(samePairFraction(kOne), 1.0);
}

TEST(RandIndex, IdentitiesAndBruteForce) {
  const Labels a = randomLabels(60, 4, 1), b = randomLabels(60, 3, 2);
  EXPECT_DOUBLE_EQ(randIndex(a, a), 1.0);
  EXPECT_DOUBLE_EQ(randIndex(a, permuted(a)), 1.0);
  EXPECT_DOUBLE_EQ(randIndex(a, b), randIndex(b, a));
  EXPECT_DOUBLE_EQ(randIndex(permuted(a), b), randIndex(a, b));
  EXPECT_NEAR(randIndex(a, b), bruteForceRandIndex(a, b), 1e-12);
  EXPECT_DOUBLE_EQ(randIndex({3}, {4}), 1.0);
}

TEST(ProbabilisticRandIndex, IsTheMeanRandIndexAndMatchesThePairDefinition) {
  EXPECT_DOUBLE_EQ(probabilisticRandIndex(kA, {kA, kB}), 0.75);
  // Eq. (1) of SHREC'12 over every pair, with p_ij averaged over three ground truths.
  const Labels s = randomLabels(40, 3, 3);
  const std::vector<Labels> truths = {randomLabels(40, 2, 4), randomLabels(40, 5, 5), s};
  double sum = 0, pairs = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      double p = 0;
      for (const auto& t : truths) p += t[i] == t[j];
      p /= 3.0;
      const double e = s[i] == s[j];
      sum += e * p + (1 - e) * (1 - p), ++pairs;
    }
  }
  EXPECT_NEAR(probabilisticRandIndex(s, truths), sum / pairs, 1e-12);
  EXPECT_THROW(probabilisticRandIndex(kA, {}), Error);
}

TEST(NormalizedProbabilisticRandIndex, HandComputedBaseline) {
  // q = p̄ = 1/3: E = 1/3 * 1/3 + 2/3 * 2/3 = 5/9.
  EXPECT_DOUBLE_EQ(expectedRandomPRI(1.0 / 3.0, {kA}), 5.0 / 9.0);
  EXPECT_DOUBLE_EQ(normalizedProbabilisticRandIndex(kA, {kA}, {kA}), 1.0);
  // PRI(B, {A}) = 1/2: (1/2 - 5/9) / (4/9) = -1/8.
  EXPECT_DOUBLE_EQ(normalizedProbabilisticRandIndex(kB, {kA}, {kA}), -1.0 / 8.0);
  EXPECT_DOUBLE_EQ(normalizedProbabilisticRandIndex(kOne, {kOne}, {kOne}), 0.0);
}

TEST(NormalizedProbabilisticRandIndex, BaselineIsTheMeanOverShuffles) {
  // Every permutation of A's 4 faces, scored against B: the mean PRI is the closed form.
  Labels shuffled = kA;
  std::sort(shuffled.begin(), shuffled.end());
  double sum = 0;
  int count = 0;
  do sum += probabilisticRandIndex(shuffled, {kB}), ++count;
  while (std::next_permutation(shuffled.begin(), shuffled.end()));
  EXPECT_NEAR(sum / count, expectedRandomPRI(samePairFraction(kA), {kB}), 1e-12);
}

TEST(HammingDistance, HandComputedCase) {
  const HammingDistance h = hammingDistance(kA, kB);
  EXPECT_DOUBLE_EQ(h.missing_rate, 0.25);
  EXPECT_DOUBLE_EQ(h.false_alarm_rate, 0.25);
  EXPECT_DOUBLE_EQ(h.distance, 0.25);
  // One segment tested against A: nothing missing, half of it a false alarm.
  const HammingDistance one = hammingDistance(kOne, kA);
  EXPECT_DOUBLE_EQ(one.missing_rate, 0.0);
  EXPECT_DOUBLE_EQ(one.false_alarm_rate, 0.5);
  const HammingDistance swapped = hammingDistance(kA, kOne);
  EXPECT_DOUBLE_EQ(swapped.missing_rate, 0.5);
  EXPECT_DOUBLE_EQ(swapped.false_alarm_rate, 0.0);
  EXPECT_DOUBLE_EQ(swapped.distance, one.distance);
  // By area: face 3 weighs 5 of 8; S1 = {0,0,1,1} against {0,0,0,1}.
  const HammingDistance area = hammingDistance(kA, kB, {1, 1, 1, 5});
  EXPECT_DOUBLE_EQ(area.missing_rate, 1.0 / 8.0);  // face 2 leaves its truth segment's best
  EXPECT_DOUBLE_EQ(area.false_alarm_rate, 1.0 / 8.0);
}

TEST(HammingDistance, IdentitiesAndPermutations) {
  const Labels a = randomLabels(50, 4, 6), b = randomLabels(50, 3, 7);
  EXPECT_DOUBLE_EQ(hammingDistance(a, permuted(a)).distance, 0.0);
  const HammingDistance ab = hammingDistance(a, b), ba = hammingDistance(b, a);
  EXPECT_DOUBLE_EQ(ab.distance, ba.distance);
  EXPECT_DOUBLE_EQ(ab.missing_rate, ba.false_alarm_rate);
  EXPECT_DOUBLE_EQ(hammingDistance(permuted(a), b).distance, ab.distance);
}

TEST(ConsistencyError, HandComputedCase) {
  // Sums of E: A -> B 1, B -> A 4/3; local minima 0 + 1/2 + 0.
  const ConsistencyError e = consistencyError(kA, kB);
  EXPECT_DOUBLE_EQ(e.global, 0.25);
  EXPECT_DOUBLE_EQ(e.local, 0.125);
  // Refinement is not penalised: against one segment both are 0.
  EXPECT_DOUBLE_EQ(consistencyError(kA, kOne).global, 0.0);
  EXPECT_DOUBLE_EQ(consistencyError(kOne, kA).local, 0.0);
}

TEST(ConsistencyError, IdentitiesAndSymmetry) {
  const Labels a = randomLabels(50, 4, 8), b = randomLabels(50, 3, 9);
  const std::vector<double> w(50, 0.5);
  EXPECT_DOUBLE_EQ(consistencyError(a, permuted(a)).global, 0.0);
  const ConsistencyError ab = consistencyError(a, b, w), ba = consistencyError(b, a, w);
  EXPECT_NEAR(ab.global, ba.global, 1e-15);
  EXPECT_NEAR(ab.local, ba.local, 1e-15);
  EXPECT_LE(ab.local, ab.global);
  // Uniform weights are counts.
  EXPECT_NEAR(consistencyError(a, b).global, ab.global, 1e-15);
}

// Grid of nx unit squares in a row; faces 2x and 2x+1 are square x.
Labels cutAt(int nx, int x_cut) {
  Labels labels(2 * nx);
  for (int f = 0; f < 2 * nx; ++f) labels[f] = f / 2 < x_cut ? 0 : 1;
  return labels;
}

TEST(CutDiscrepancy, HandComputedShiftOfOneSquare) {
  const MeshArrays mesh = testing::grid(4, 1);
  // Cuts at x = 2 and x = 1: every cut vertex is one edge from the other cut, both ways.
  // avgRadius: 8 faces of equal area, centroids (x + 2/3, 1/3) and (x + 1/3, 2/3), centre (2, 1/2).
  double radius = 0;
  for (double dx : {1.0 / 3, 2.0 / 3, 4.0 / 3, 5.0 / 3})
    radius += 2 * std::sqrt(dx * dx + 1.0 / 36);
  radius /= 8;
  EXPECT_NEAR(cutDiscrepancy(mesh, cutAt(4, 2), cutAt(4, 1)), 2.0 / radius, 1e-6);
}

TEST(CutDiscrepancy, IdentitiesAndUndefinedCase) {
  const MeshArrays mesh = testing::grid(6, 1);
  EXPECT_DOUBLE_EQ(cutDiscrepancy(mesh, cutAt(6, 3), cutAt(6, 3)), 0.0);
  Labels relabelled = cutAt(6, 3);
  for (auto& l : relabelled) l = 4 - l;
  EXPECT_DOUBLE_EQ(cutDiscrepancy(mesh, cutAt(6, 3), relabelled), 0.0);
  const double one = cutDiscrepancy(mesh, cutAt(6, 2), cutAt(6, 3));
  EXPECT_NEAR(cutDiscrepancy(mesh, cutAt(6, 2), cutAt(6, 4)), 2 * one, 1e-6);
  EXPECT_DOUBLE_EQ(cutDiscrepancy(mesh, cutAt(6, 4), cutAt(6, 2)),
                   cutDiscrepancy(mesh, cutAt(6, 2), cutAt(6, 4)));
  const Labels one_segment(12, 0);
  EXPECT_DOUBLE_EQ(cutDiscrepancy(mesh, one_segment, one_segment), 0.0);
  EXPECT_TRUE(std::isnan(cutDiscrepancy(mesh, cutAt(6, 3), one_segment)));
  EXPECT_THROW(cutDiscrepancy(mesh, {0, 1}, cutAt(6, 3)), Error);
}

TEST(CutDiscrepancy, OtherComponentFallsBackToEuclidean) {
  // Two squares 10 apart; the first labelling cuts only the left one, the second only the
  // right one: the cut vertices of the left square reach the right cut only through space.
  MeshArrays mesh;
  mesh.points = {{0, 0, 0},  {1, 0, 0},  {1, 1, 0},  {0, 1, 0},
                 {10, 0, 0}, {11, 0, 0}, {11, 1, 0}, {10, 1, 0}};
  mesh.addFace({0, 1, 2}), mesh.addFace({0, 2, 3}), mesh.addFace({4, 5, 6}),
      mesh.addFace({4, 6, 7});
  const double cd = cutDiscrepancy(mesh, {0, 1, 2, 2}, {0, 0, 1, 2});
  EXPECT_TRUE(std::isfinite(cd));
  EXPECT_GT(cd, 1.0);
}

TEST(SegmentationComparison, SelfIsPerfect) {
  const MeshArrays mesh = testing::grid(6, 1);
  const std::vector<double> areas(12, 0.5);
  const Labels s = cutAt(6, 3);
  const SegmentationComparison c = compareSegmentation(mesh, areas, s, {s, permuted(s)});
  EXPECT_DOUBLE_EQ(c.rand_index, 1.0);
  EXPECT_DOUBLE_EQ(c.pri, 1.0);
  EXPECT_DOUBLE_EQ(c.npri, 1.0);
  EXPECT_DOUBLE_EQ(c.cut_discrepancy, 0.0);
  EXPECT_EQ(c.cut_discrepancy_defined, 2);
  EXPECT_DOUBLE_EQ(c.hamming, 0.0);
  EXPECT_DOUBLE_EQ(c.gce, 0.0);
  EXPECT_DOUBLE_EQ(c.lce, 0.0);
  // Against a worse segmentation the distances grow and the indices drop.
  const SegmentationComparison worse = compareSegmentation(mesh, areas, cutAt(6, 1), {s});
  EXPECT_LT(worse.rand_index, 1.0);
  EXPECT_LT(worse.npri, 1.0);
  EXPECT_GT(worse.cut_discrepancy, 0.0);
  EXPECT_GT(worse.hamming, 0.0);
  EXPECT_THROW(compareSegmentation(mesh, areas, s, {}), Error);
}

}  // namespace
}  // namespace grabcut3d
