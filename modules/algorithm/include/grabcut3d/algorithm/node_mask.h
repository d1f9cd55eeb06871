#pragma once

#include <cstdint>
#include <vector>

namespace grabcut3d {

/// One flag per node of a SurfaceGraph, 1 = in the set: the box's foreground F, the current
/// foreground of the refinement, the labels of a cut (1 = object).
using NodeMask = std::vector<std::uint8_t>;

/// A node's label constraint from the corrective clicks.
enum class Constraint : std::int8_t { Free = -1, Background = 0, Object = 1 };

/// One constraint per node (empty: every node free).
using NodeConstraints = std::vector<Constraint>;

/// The number of nodes set in `mask`.
inline std::int64_t countSet(const NodeMask& mask) {
  std::int64_t count = 0;
  for (std::uint8_t m : mask) count += m ? 1 : 0;
  return count;
}

}  // namespace grabcut3d
