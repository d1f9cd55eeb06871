#include "grabcut3d/evaluation/segmentation_comparison.h"

#include <cmath>
#include <limits>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/consistency_error.h"
#include "grabcut3d/evaluation/cut_discrepancy.h"
#include "grabcut3d/evaluation/hamming_distance.h"
#include "grabcut3d/evaluation/rand_index.h"

namespace grabcut3d {

SegmentationComparison compareSegmentation(
    const MeshArrays& mesh, const std::vector<double>& areas,
    const std::vector<std::int32_t>& segmentation,
    const std::vector<std::vector<std::int32_t>>& ground_truths) {
  if (ground_truths.empty()) throw Error("segmentation comparison: no ground truth");
  SegmentationComparison c;
  double cd_sum = 0;
  for (const auto& truth : ground_truths) {
    c.rand_index += randIndex(segmentation, truth);
    const double cd = cutDiscrepancy(mesh, segmentation, truth);
    if (!std::isnan(cd)) cd_sum += cd, ++c.cut_discrepancy_defined;
    const HammingDistance hd = hammingDistance(segmentation, truth, areas);
    c.hamming += hd.distance, c.hamming_rm += hd.missing_rate, c.hamming_rf += hd.false_alarm_rate;
    const ConsistencyError ce = consistencyError(segmentation, truth, areas);
    c.gce += ce.global, c.lce += ce.local;
  }
  const double k = static_cast<double>(ground_truths.size());
  c.rand_index /= k, c.hamming /= k, c.hamming_rm /= k, c.hamming_rf /= k, c.gce /= k, c.lce /= k;
  c.pri = c.rand_index;
  c.npri = normalizedProbabilisticRandIndex(segmentation, ground_truths, ground_truths);
  c.cut_discrepancy = c.cut_discrepancy_defined > 0 ? cd_sum / c.cut_discrepancy_defined
                                                    : std::numeric_limits<double>::quiet_NaN();
  return c;
}

}  // namespace grabcut3d
