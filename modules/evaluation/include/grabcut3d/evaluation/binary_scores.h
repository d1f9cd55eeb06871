#pragma once

#include <cstdint>
#include <vector>

namespace grabcut3d {

/// Agreement of a predicted object mask with the true one, by count and, when weights (face
/// areas) are given, by weight. IoU = TP / (TP + FP + FN); precision = TP / (TP + FP);
/// recall = TP / (TP + FN). An empty union gives IoU 1 (both agree there is nothing).
struct BinaryScores {
  double true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
  double iou() const;
  double precision() const;
  double recall() const;
};

/// `predicted` and `truth` have one entry per element (non-zero = object); `weights` is empty
/// (count) or one weight per element. Throws grabcut3d::Error on mismatched sizes.
BinaryScores scoreBinary(const std::vector<std::uint8_t>& predicted,
                         const std::vector<std::uint8_t>& truth,
                         const std::vector<double>& weights = {});

}  // namespace grabcut3d
