#include "grabcut3d/evaluation/rand_index.h"

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/contingency_table.h"

namespace grabcut3d {
namespace {

double pairs(double count) {
  return 0.5 * count * (count - 1.0);
}

double sumOfPairs(const std::vector<double>& sizes) {
  double sum = 0;
  for (double size : sizes) sum += pairs(size);
  return sum;
}

void requireGroundTruths(const std::vector<std::vector<std::int32_t>>& ground_truths) {
  if (ground_truths.empty()) throw Error("probabilistic Rand index: no ground truth");
}

}  // namespace

double randIndex(const std::vector<std::int32_t>& first, const std::vector<std::int32_t>& second) {
  const ContingencyTable table = contingencyTable(first, second);
  const double all = pairs(static_cast<double>(table.elements));
  if (all <= 0) return 1.0;
  double both = 0;
  for (const auto& cell : table.cells) both += pairs(cell.weight);
  const double disagree = sumOfPairs(table.row_sums) + sumOfPairs(table.column_sums) - 2 * both;
  return 1.0 - disagree / all;
}

double samePairFraction(const std::vector<std::int32_t>& labels) {
  const ContingencyTable table = contingencyTable(labels, labels);
  const double all = pairs(static_cast<double>(table.elements));
  return all > 0 ? sumOfPairs(table.row_sums) / all : 1.0;
}

double probabilisticRandIndex(const std::vector<std::int32_t>& segmentation,
                              const std::vector<std::vector<std::int32_t>>& ground_truths) {
  requireGroundTruths(ground_truths);
  double sum = 0;
  for (const auto& truth : ground_truths) sum += randIndex(segmentation, truth);
  return sum / static_cast<double>(ground_truths.size());
}

double expectedRandomPRI(double q, const std::vector<std::vector<std::int32_t>>& ground_truths) {
  requireGroundTruths(ground_truths);
  double p_bar = 0;
  for (const auto& truth : ground_truths) p_bar += samePairFraction(truth);
  p_bar /= static_cast<double>(ground_truths.size());
  return q * p_bar + (1.0 - q) * (1.0 - p_bar);
}

double normalizedProbabilisticRandIndex(
    const std::vector<std::int32_t>& segmentation,
    const std::vector<std::vector<std::int32_t>>& ground_truths,
    const std::vector<std::vector<std::int32_t>>& baseline_set) {
  if (baseline_set.empty()) throw Error("normalized probabilistic Rand index: no baseline");
  double q = 0;
  for (const auto& labels : baseline_set) q += samePairFraction(labels);
  q /= static_cast<double>(baseline_set.size());
  const double expected = expectedRandomPRI(q, ground_truths);
  if (expected >= 1.0 - 1e-15) return 0.0;
  return (probabilisticRandIndex(segmentation, ground_truths) - expected) / (1.0 - expected);
}

}  // namespace grabcut3d
