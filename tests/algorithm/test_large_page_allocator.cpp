#include <cstdint>
#include <numeric>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/large_page_allocator.h"

namespace grabcut3d {
namespace {

using detail::kLargeArrayBytes;
using detail::LargeArray;

TEST(LargePageAllocator, LargeArraysStartOnAHugePageBoundary) {
  LargeArray<double> large(kLargeArrayBytes / sizeof(double) + 1, 1.5);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % (std::uintptr_t(2) << 20), 0u);
  for (double value : large) ASSERT_EQ(value, 1.5);
  LargeArray<double> small(16, 2.5);
  EXPECT_EQ(small.size(), 16u);
  EXPECT_EQ(small.back(), 2.5);
}

TEST(LargePageAllocator, GrowingAcrossTheThresholdKeepsTheValues) {
  LargeArray<std::int64_t> values;
  const std::int64_t count = 3 * static_cast<std::int64_t>(kLargeArrayBytes / sizeof(std::int64_t));
  for (std::int64_t i = 0; i < count; ++i) values.push_back(i * 7);
  ASSERT_EQ(static_cast<std::int64_t>(values.size()), count);
  for (std::int64_t i = 0; i < count; i += 4099) ASSERT_EQ(values[i], i * 7);
  EXPECT_EQ(values.back(), (count - 1) * 7);
  values.resize(10);
  values.shrink_to_fit();  // back below the threshold: an ordinary block
  EXPECT_EQ(std::accumulate(values.begin(), values.end(), std::int64_t(0)), 7 * 45);
}

TEST(LargePageAllocator, CopiesAndMovesOwnTheirMemory) {
  LargeArray<int> original(kLargeArrayBytes / sizeof(int) * 2, 3);
  LargeArray<int> copy = original;
  copy[0] = 4;
  EXPECT_EQ(original[0], 3);
  LargeArray<int> moved = std::move(copy);
  EXPECT_EQ(moved[0], 4);
  EXPECT_EQ(moved.size(), original.size());
}

TEST(LargePageAllocator, AnImpossibleSizeThrowsBadAlloc) {
  detail::LargePageAllocator<double> allocator;
  EXPECT_THROW(allocator.allocate(std::size_t(-1) / 4), std::bad_alloc);
}

}  // namespace
}  // namespace grabcut3d
