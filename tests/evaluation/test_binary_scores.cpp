#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/binary_scores.h"

namespace grabcut3d {
namespace {

TEST(BinaryScores, HandComputedCase) {
  // TP = 2 (0, 1), FP = 1 (2), FN = 1 (3), TN = 1 (4).
  const BinaryScores s = scoreBinary({1, 1, 1, 0, 0}, {1, 1, 0, 1, 0});
  EXPECT_DOUBLE_EQ(s.iou(), 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(s.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.recall(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.true_negative, 1.0);
}

TEST(BinaryScores, WeightsCountByArea) {
  const BinaryScores s = scoreBinary({1, 1, 0}, {1, 0, 1}, {3.0, 1.0, 2.0});
  EXPECT_DOUBLE_EQ(s.iou(), 3.0 / 6.0);
}

TEST(BinaryScores, IdentityAndDisjoint) {
  const std::vector<std::uint8_t> a = {0, 1, 1, 0, 1};
  EXPECT_DOUBLE_EQ(scoreBinary(a, a).iou(), 1.0);
  std::vector<std::uint8_t> complement(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) complement[i] = !a[i];
  EXPECT_DOUBLE_EQ(scoreBinary(a, complement).iou(), 0.0);
  EXPECT_THROW(scoreBinary(a, {1}), Error);
}

}  // namespace
}  // namespace grabcut3d
