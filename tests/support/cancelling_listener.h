#pragma once

// A stage listener that cancels a segmentation at a chosen stage, so that a test of "cancelled
// while it runs" does not depend on timing.

#include <cstddef>
#include <string>
#include <vector>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/stage_timer.h"

namespace grabcut3d::testing {

/// Records the stages it hears in `heard` (cleared first) and cancels `token` as stage number
/// `at` (counted from 0) starts.
inline StageListener cancellingAtStage(std::vector<std::string>& heard, CancelToken token,
                                       std::size_t at) {
  heard.clear();
  return [&heard, token, at](const std::string& stage) {
    heard.push_back(stage);
    if (heard.size() == at + 1) token.cancel();
  };
}

}  // namespace grabcut3d::testing
