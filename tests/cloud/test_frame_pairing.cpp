// NearestFramePairing: each depth frame with the colour frame nearest in time, as the frames of
// a recording arrive (interleaved, each stream in time order).

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grabcut3d/cloud/frame_pairing.h"

namespace grabcut3d {
namespace {

/// Feeds "d<time>" / "c<time>" events (times in ms) in order, then the end; returns the
/// colour index paired with each depth frame, in depth order.
std::vector<std::int64_t> pairs(const std::vector<std::string>& events) {
  NearestFramePairing pairing;
  std::vector<std::int64_t> colour_of;
  auto take = [&](const std::optional<FramePair>& paired) {
    if (!paired) return;
    EXPECT_EQ(paired->primary, std::int64_t(colour_of.size())) << "depth frames out of order";
    colour_of.push_back(paired->secondary);
  };
  for (const std::string& event : events) {
    const std::uint64_t time = std::stoull(event.substr(1)) * 1000;
    take(event[0] == 'd' ? pairing.primary(time) : pairing.secondary(time));
  }
  take(pairing.end());
  EXPECT_FALSE(pairing.waiting());
  return colour_of;
}

TEST(NearestFramePairing, EqualTimesPairByIndex) {
  EXPECT_EQ(pairs({"d0", "c0", "d33", "c33", "d66", "c66"}), (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(NearestFramePairing, ColourAFewMillisecondsOffGoesWithItsDepth) {
  // Colour 4 ms after its depth, and 12 ms before it.
  EXPECT_EQ(pairs({"d0", "c4", "d33", "c37", "d66", "c70"}), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(pairs({"c0", "d12", "c33", "d45", "c66", "d78"}), (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(NearestFramePairing, ADroppedColourFrameLeavesTheNearestOther) {
  // Colour 33 is missing: depth 33 is paired when depth 66 comes, with colour 0, the last so
  // far; colour 66 (index 1) goes with depth 66.
  EXPECT_EQ(pairs({"d0", "c0", "d33", "d66", "c66", "d100", "c100"}),
            (std::vector<std::int64_t>{0, 0, 1, 2}));
  // A depth frame 20 ms before a colour frame and 13 ms after the previous one: the previous.
  EXPECT_EQ(pairs({"c0", "d0", "c20", "d33", "c53"}), (std::vector<std::int64_t>{0, 1}));
}

TEST(NearestFramePairing, DepthBeforeAnyColourAndAfterTheLast) {
  // No colour yet: -1; colour that ended: the last one.
  EXPECT_EQ(pairs({"d0", "d33", "c40", "d66", "d100"}), (std::vector<std::int64_t>{-1, 0, 0, 0}));
  EXPECT_EQ(pairs({"d0", "d33"}), (std::vector<std::int64_t>{-1, -1}));
}

TEST(NearestFramePairing, HoldsAtMostOneDepthFrame) {
  NearestFramePairing pairing;
  EXPECT_FALSE(pairing.primary(0));
  EXPECT_TRUE(pairing.waiting());
  const auto first = pairing.primary(33'000);  // the first one cannot wait any longer
  ASSERT_TRUE(first);
  EXPECT_EQ(first->primary, 0);
  EXPECT_EQ(first->secondary, -1);
  EXPECT_FALSE(pairing.secondary(10'000));  // before the waiting frame: not its pair
  const auto second = pairing.secondary(40'000);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->primary, 1);
  EXPECT_EQ(second->secondary, 1);  // 7 ms off, against 23 ms for colour 0
  EXPECT_FALSE(pairing.waiting());
  EXPECT_FALSE(pairing.end());
}

}  // namespace
}  // namespace grabcut3d
