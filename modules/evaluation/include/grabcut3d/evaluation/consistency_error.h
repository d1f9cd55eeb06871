#pragma once

#include <cstdint>
#include <vector>

namespace grabcut3d {

/// Consistency errors of Martin et al. (2001) as used by Chen et al. (2009). For an element p
/// with segment R(S, p), E(S1, S2, p) = |R(S1, p) \ R(S2, p)| / |R(S1, p)|, and
///   GCE = 1/|S| min(sum_p w_p E(S1, S2, p), sum_p w_p E(S2, S1, p)),
///   LCE = 1/|S| sum_p w_p min(E(S1, S2, p), E(S2, S1, p)).
/// Weights are face areas when given (as in the benchmark), 1 otherwise. Both are symmetric,
/// in [0, 1), 0 when one partition refines the other (so 0 against the one-segment labelling:
/// they do not penalise refinement), and LCE <= GCE. Computed from the contingency table:
/// elements of cell (a, b) have E(S1, S2, p) = (r_a - n_ab) / r_a.
struct ConsistencyError {
  double global = 0;
  double local = 0;
};

ConsistencyError consistencyError(const std::vector<std::int32_t>& first,
                                  const std::vector<std::int32_t>& second,
                                  const std::vector<double>& weights = {});

}  // namespace grabcut3d
