#include "grabcut3d/evaluation/consistency_error.h"

#include <algorithm>

#include "grabcut3d/evaluation/contingency_table.h"

namespace grabcut3d {

ConsistencyError consistencyError(const std::vector<std::int32_t>& first,
                                  const std::vector<std::int32_t>& second,
                                  const std::vector<double>& weights) {
  const ContingencyTable table = contingencyTable(first, second, weights);
  ConsistencyError result;
  if (table.total <= 0) return result;
  double first_to_second = 0, second_to_first = 0, local = 0;
  for (const auto& cell : table.cells) {
    const double row = table.row_sums[cell.row], column = table.column_sums[cell.column];
    const double e12 = row > 0 ? (row - cell.weight) / row : 0.0;
    const double e21 = column > 0 ? (column - cell.weight) / column : 0.0;
    first_to_second += cell.weight * e12;
    second_to_first += cell.weight * e21;
    local += cell.weight * std::min(e12, e21);
  }
  result.global = std::min(first_to_second, second_to_first) / table.total;
  result.local = local / table.total;
  return result;
}

}  // namespace grabcut3d
