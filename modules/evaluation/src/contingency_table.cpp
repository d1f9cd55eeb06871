#include "grabcut3d/evaluation/contingency_table.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {
namespace {

// Dense ids 0.. in increasing label order, and their count.
std::vector<std::int32_t> renumber(const std::vector<std::int32_t>& labels, std::int32_t& count) {
  std::vector<std::int32_t> values(labels);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::vector<std::int32_t> ids(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
    ids[i] = static_cast<std::int32_t>(std::lower_bound(values.begin(), values.end(), labels[i]) -
                                       values.begin());
  count = static_cast<std::int32_t>(values.size());
  return ids;
}

}  // namespace

ContingencyTable contingencyTable(const std::vector<std::int32_t>& first,
                                  const std::vector<std::int32_t>& second,
                                  const std::vector<double>& weights) {
  if (first.size() != second.size() || (!weights.empty() && weights.size() != first.size())) {
    throw Error("contingency table: labellings of " + std::to_string(first.size()) + " and " +
                std::to_string(second.size()) + " elements with " + std::to_string(weights.size()) +
                " weights do not match");
  }
  ContingencyTable table;
  std::int32_t rows = 0, columns = 0;
  const std::vector<std::int32_t> a = renumber(first, rows);
  const std::vector<std::int32_t> b = renumber(second, columns);
  table.row_sums.assign(rows, 0.0);
  table.column_sums.assign(columns, 0.0);
  table.elements = static_cast<std::int64_t>(first.size());

  std::vector<std::int64_t> keys(first.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    keys[i] = static_cast<std::int64_t>(a[i]) * columns + b[i];
  std::vector<std::size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&keys](std::size_t x, std::size_t y) { return keys[x] < keys[y]; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const double w = weights.empty() ? 1.0 : weights[i];
    if (w < 0) throw Error("contingency table: weight " + std::to_string(i) + " is negative");
    if (table.cells.empty() || keys[order[k - 1]] != keys[i])
      table.cells.push_back({a[i], b[i], 0.0});
    table.cells.back().weight += w;
    table.row_sums[a[i]] += w;
    table.column_sums[b[i]] += w;
    table.total += w;
  }
  return table;
}

}  // namespace grabcut3d
