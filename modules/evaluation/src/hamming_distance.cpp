#include "grabcut3d/evaluation/hamming_distance.h"

#include <algorithm>

#include "grabcut3d/evaluation/contingency_table.h"

namespace grabcut3d {

HammingDistance hammingDistance(const std::vector<std::int32_t>& segmentation,
                                const std::vector<std::int32_t>& ground_truth,
                                const std::vector<double>& weights) {
  const ContingencyTable table = contingencyTable(segmentation, ground_truth, weights);
  HammingDistance result;
  if (table.total <= 0) return result;
  // Largest overlap of each ground-truth segment (column) and of each tested segment (row).
  std::vector<double> best_in_column(table.column_sums.size(), 0.0);
  std::vector<double> best_in_row(table.row_sums.size(), 0.0);
  for (const auto& cell : table.cells) {
    best_in_column[cell.column] = std::max(best_in_column[cell.column], cell.weight);
    best_in_row[cell.row] = std::max(best_in_row[cell.row], cell.weight);
  }
  double kept_columns = 0, kept_rows = 0;
  for (double w : best_in_column) kept_columns += w;
  for (double w : best_in_row) kept_rows += w;
  result.missing_rate = (table.total - kept_columns) / table.total;
  result.false_alarm_rate = (table.total - kept_rows) / table.total;
  result.distance = 0.5 * (result.missing_rate + result.false_alarm_rate);
  return result;
}

}  // namespace grabcut3d
