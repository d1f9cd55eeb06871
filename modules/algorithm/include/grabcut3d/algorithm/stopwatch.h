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
  /// Seconds since construction or the previous lap; the lap goes on.
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace grabcut3d
