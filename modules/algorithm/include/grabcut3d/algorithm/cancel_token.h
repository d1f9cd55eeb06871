#pragma once

#include <atomic>
#include <memory>
#include <utility>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

/// What a cancelled segmentation throws: a distinct type, so that a caller that cancelled on
/// purpose (the viewer, when a new box replaces the one being cut) can tell it from bad input.
class Cancelled : public Error {
 public:
  Cancelled() : Error("the segmentation was cancelled") {}
};

/// Cooperative cancellation: one thread calls cancel(), the thread running the segmentation
/// sees it at the next stage boundary or poll inside a long loop and throws Cancelled. Copies
/// share one flag, so the token handed to a solver can be cancelled through any copy. A token
/// stays cancelled: each segmentation that may be cancelled gets a fresh one.
class CancelToken {
 public:
  CancelToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}

  void cancel() const { flag_->store(true, std::memory_order_relaxed); }
  /// Relaxed: the flag orders nothing else; a poll sees it a few iterations late at worst.
  bool cancelled() const { return flag_->load(std::memory_order_relaxed); }
  void throwIfCancelled() const {
    if (cancelled()) throw Cancelled();
  }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

/// A token's check for hot loops: poll() costs a decrement, and reads the shared flag on the
/// first call and then every `period` calls, so a loop of cheap iterations stays as fast.
class CancelPoll {
 public:
  static constexpr int kDefaultPeriod = 4096;

  explicit CancelPoll(CancelToken token = {}, int period = kDefaultPeriod)
      : token_(std::move(token)), period_(period) {}

  void poll() {
    if (--countdown_ > 0) return;
    countdown_ = period_;
    token_.throwIfCancelled();
  }

 private:
  CancelToken token_;
  int period_;
  int countdown_ = 1;  // the first poll reads the flag: a token cancelled beforehand stops at once
};

}  // namespace grabcut3d
