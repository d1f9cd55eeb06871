#include "grabcut3d/cloud/frame_pairing.h"

namespace grabcut3d {

namespace {
std::uint64_t distance(std::uint64_t a, std::uint64_t b) {
  return a > b ? a - b : b - a;
}
}  // namespace

std::optional<FramePair> NearestFramePairing::primary(std::uint64_t timestamp) {
  std::optional<FramePair> paired = end();
  waiting_ = true;
  waiting_time_ = timestamp;
  ++primaries_;
  return paired;
}

std::optional<FramePair> NearestFramePairing::secondary(std::uint64_t timestamp) {
  std::optional<FramePair> paired;
  if (waiting_ && timestamp >= waiting_time_) {
    const bool earlier_nearer = secondaries_ > 0 && distance(last_secondary_time_, waiting_time_) <
                                                        distance(timestamp, waiting_time_);
    paired = FramePair{primaries_ - 1, earlier_nearer ? secondaries_ - 1 : secondaries_};
    waiting_ = false;
  }
  last_secondary_time_ = timestamp;
  ++secondaries_;
  return paired;
}

std::optional<FramePair> NearestFramePairing::end() {
  if (!waiting_) return std::nullopt;
  waiting_ = false;
  return FramePair{primaries_ - 1, secondaries_ - 1};
}

}  // namespace grabcut3d
