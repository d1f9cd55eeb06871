// The subcommands of grabcut3d_bench (bench.cpp dispatches them): each takes its arguments after
// the command word and returns the exit status.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grabcut3d::bench {

/// A scene size: its text as given ("362k") and its face count.
struct Size {
  std::string label;
  std::int64_t faces;
};

/// A comma-separated list of sizes (k = 1e3, M = 1e6); throws Error naming `what` (the option
/// or argument) when an item is not a size or the list is empty.
std::vector<Size> parseSizes(const std::string& text, const std::string& what);

/// The scaling run: ours against the baseline and the max-flow solvers (scale.cpp).
int runScale(const std::vector<std::string>& arguments);

}  // namespace grabcut3d::bench
