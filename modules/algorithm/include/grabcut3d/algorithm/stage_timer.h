#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"

namespace grabcut3d {

/// Seconds spent per stage, in the order the stages first ran.
using StageTimings = std::vector<std::pair<std::string, double>>;

/// Told the name of each stage as it starts (e.g. to show progress on a long cut); called on
/// the thread that runs the stages.
using StageListener = std::function<void(const std::string& stage)>;

/// Times named stages into a StageTimings: `auto timing = timer.stage("max_flow");` adds the
/// seconds until the end of the scope (or until timing.stop()) to that entry, created on first
/// use and summed over repeats (the refinement's iterations). A listener, when given and set,
/// hears each stage's name as it starts. A cancel token, when given, is checked as each stage
/// starts (after the listener, which may be the one that cancels): a cancelled token makes
/// stage() throw Cancelled before the stage does any work.
class StageTimer {
 public:
  explicit StageTimer(StageTimings& timings, const StageListener* listener = nullptr,
                      const CancelToken* cancel = nullptr)
      : timings_(timings), listener_(listener), cancel_(cancel) {}

  class Scope {
   public:
    Scope(StageTimings& timings, std::size_t entry)
        : timings_(timings), entry_(entry), start_(std::chrono::steady_clock::now()) {}
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    ~Scope() { stop(); }
    /// Ends the stage before the end of the scope.
    void stop() {
      if (stopped_) return;
      stopped_ = true;
      timings_[entry_].second +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

   private:
    StageTimings& timings_;
    std::size_t entry_;
    std::chrono::steady_clock::time_point start_;
    bool stopped_ = false;
  };

  Scope stage(const std::string& name) {
    if (listener_ && *listener_) (*listener_)(name);
    if (cancel_) cancel_->throwIfCancelled();
    std::size_t entry = 0;
    while (entry < timings_.size() && timings_[entry].first != name) ++entry;
    if (entry == timings_.size()) timings_.emplace_back(name, 0.0);
    return Scope(timings_, entry);
  }

 private:
  StageTimings& timings_;
  const StageListener* listener_;
  const CancelToken* cancel_;
};

}  // namespace grabcut3d
