#pragma once

#include <cstdint>
#include <vector>

namespace grabcut3d {

/// Hamming distance of Chen et al. (2009), after Huang and Dom (1995). With S1 the segmentation
/// under test and S2 the ground truth, D_H(S1 => S2) = sum_j |R2_j \ R1_best(j)| where R1_best(j)
/// is the segment of S1 overlapping R2_j most, and
///   missing rate     Rm = D_H(S1 => S2) / |S|,
///   false alarm rate Rf = D_H(S2 => S1) / |S|,
///   HD = (Rm + Rf) / 2 (symmetric in S1, S2; Rm and Rf swap).
/// |.| is the total weight: face areas when `weights` is given (as in the benchmark), counts
/// otherwise. All three are in [0, 1), 0 for identical partitions.
struct HammingDistance {
  double missing_rate = 0;
  double false_alarm_rate = 0;
  double distance = 0;
};

HammingDistance hammingDistance(const std::vector<std::int32_t>& segmentation,
                                const std::vector<std::int32_t>& ground_truth,
                                const std::vector<double>& weights = {});

}  // namespace grabcut3d
