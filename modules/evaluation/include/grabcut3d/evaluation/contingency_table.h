#pragma once

#include <cstdint>
#include <vector>

namespace grabcut3d {

/// The overlap of two labellings of the same n elements (faces or points): row a is segment a
/// of the first labelling, column b segment b of the second, cell (a, b) the weight of the
/// elements labelled a in the first and b in the second. Labels are any integers; they are
/// renumbered 0.. in increasing order, so the table (and every metric built on it) does not
/// depend on the label values, only on the partition they induce.
struct ContingencyTable {
  struct Cell {
    std::int32_t row = 0, column = 0;
    double weight = 0;
  };
  std::vector<double> row_sums;     ///< weight of each segment of the first labelling
  std::vector<double> column_sums;  ///< weight of each segment of the second labelling
  std::vector<Cell> cells;          ///< the non-empty cells, sorted by (row, column)
  double total = 0;                 ///< total weight
  std::int64_t elements = 0;        ///< n
};

/// `weights` is empty (every element weighs 1) or has one non-negative weight per element.
/// Throws grabcut3d::Error naming the sizes when they differ. O(n log n).
ContingencyTable contingencyTable(const std::vector<std::int32_t>& first,
                                  const std::vector<std::int32_t>& second,
                                  const std::vector<double>& weights = {});

}  // namespace grabcut3d
