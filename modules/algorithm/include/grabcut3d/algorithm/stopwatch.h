#pragma once

#include <chrono>

namespace grabcut3d {

/// Wall-clock seconds for the per-stage timings every tool reports.
class Stopwatch {
 public:
  /// Seconds since construction or the previous lap; starts the next lap.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace grabcut3d
