#pragma once

#include <cstdint>
#include <vector>

namespace grabcut3d {

/// Rand index of two labellings of the same n elements (faces): the fraction of the n(n-1)/2
/// unordered pairs on which they agree (same segment in both, or different in both). 1 for
/// identical partitions. Pairs are counted, not weighted. Computed from the contingency table
/// in O(n log n): disagreements = sum_a C(r_a, 2) + sum_b C(c_b, 2) - 2 sum_ab C(n_ab, 2).
/// n < 2 gives 1. Chen et al. (2009) plot 1 - RI; we report RI itself.
double randIndex(const std::vector<std::int32_t>& first, const std::vector<std::int32_t>& second);

/// The fraction of unordered pairs that share a segment: sum_a C(r_a, 2) / C(n, 2) (1 for n < 2).
double samePairFraction(const std::vector<std::int32_t>& labels);

/// 3D Probabilistic Rand Index (SHREC'12 eq. 1; Benhabiles et al. 2010; Unnikrishnan et al.
/// 2007) of `segmentation` against the ground truths {S_k}:
///   PRI = 1/C(n,2) sum_{i<j} e_ij p_ij + (1 - e_ij)(1 - p_ij),  p_ij = 1/K sum_k I(same in S_k).
/// The summand is linear in p_ij, so PRI = 1/K sum_k RI(segmentation, S_k): no pair loop.
/// Throws grabcut3d::Error for no ground truth or mismatched sizes.
double probabilisticRandIndex(const std::vector<std::int32_t>& segmentation,
                              const std::vector<std::vector<std::int32_t>>& ground_truths);

/// Expected PRI of a random segmentation under the permutation model: a labelling whose
/// same-segment pair probability is q for every pair (a uniformly random shuffle of the
/// elements of a labelling with same-pair fraction q has exactly that). With
/// p̄ = 1/K sum_k samePairFraction(S_k) the mean over pairs of p_ij,
///   E[PRI] = q p̄ + (1 - q)(1 - p̄).
double expectedRandomPRI(double q, const std::vector<std::vector<std::int32_t>>& ground_truths);

/// 3D-NPRI = (PRI - E[PRI]) / (1 - E[PRI]) (max PRI = 1 as in Unnikrishnan et al.): 1 for a
/// perfect match, 0 at the random baseline, negative below it. It is not bounded by -1: its
/// minimum is -E / (1 - E), below -1 whenever E > 1/2 (coarse ground truths).
/// The random baseline: segmentations drawn by shuffling the faces of a segmentation picked
/// uniformly from `baseline_set` (q = the mean same-pair fraction of that set); pass the model's
/// own ground truths, as grabcut3d_eval does, for a baseline with the granularity of the human
/// segmentations that is the same for every method scored. When E[PRI] = 1 (all ground truths
/// and baselines one segment) the index is undefined and 0 is returned.
double normalizedProbabilisticRandIndex(const std::vector<std::int32_t>& segmentation,
                                        const std::vector<std::vector<std::int32_t>>& ground_truths,
                                        const std::vector<std::vector<std::int32_t>>& baseline_set);

}  // namespace grabcut3d
