#pragma once

#include <cstdint>
#include <optional>

namespace grabcut3d {

/// A frame of the primary stream and the secondary frame it goes with (-1: none), both counted
/// from 0 in their own stream.
struct FramePair {
  std::int64_t primary = -1, secondary = -1;
};

/// Pairs each frame of a primary stream (depth) with the frame of a secondary stream (colour)
/// nearest in time, while the frames of both arrive interleaved and each stream in time order, so
/// that no more than one frame of each has to be held: a primary frame waits until the first
/// secondary frame at or after it (then it goes with that one or the one before, whichever is
/// nearer; this one on a tie), or the next primary frame, or the end (then with the last
/// secondary frame so far). A real recording's colour runs a few milliseconds off its depth and
/// drops frames now and then; nearest in time, not equal index, is what belongs together.
class NearestFramePairing {
 public:
  /// A primary frame at `timestamp`. Returns the frame that waited, if one did: no secondary
  /// frame came after it.
  std::optional<FramePair> primary(std::uint64_t timestamp);
  /// A secondary frame at `timestamp`. Returns the waiting primary frame's pair if this frame is
  /// at or after it.
  std::optional<FramePair> secondary(std::uint64_t timestamp);
  /// No secondary frame is left to come: the waiting primary frame, if any, with the last one.
  std::optional<FramePair> end();
  bool waiting() const { return waiting_; }

 private:
  std::int64_t primaries_ = 0, secondaries_ = 0;
  std::uint64_t waiting_time_ = 0, last_secondary_time_ = 0;
  bool waiting_ = false;
};

}  // namespace grabcut3d
