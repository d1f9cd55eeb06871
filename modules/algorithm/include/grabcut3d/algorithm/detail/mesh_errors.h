// Internal: the errors every mesh check raises, worded once (docs/robustness.md quotes them).
#pragma once

#include <cstdint>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d::detail {

[[noreturn]] inline void throwTooFewCorners(std::int64_t face, std::int64_t size) {
  throw Error("mesh: face " + std::to_string(face) + " has " + std::to_string(size) +
              " vertices; a face needs at least 3");
}

[[noreturn]] inline void throwVertexOutOfRange(std::int64_t face, std::int64_t vertex,
                                               std::int64_t num_points) {
  throw Error("mesh: face " + std::to_string(face) + " names vertex " + std::to_string(vertex) +
              ", outside the " + std::to_string(num_points) + " vertices");
}

[[noreturn]] inline void throwNotFinite(std::int64_t vertex) {
  throw Error("mesh: vertex " + std::to_string(vertex) +
              " has a non-finite coordinate (NaN or infinity); expected finite x, y, z");
}

}  // namespace grabcut3d::detail
