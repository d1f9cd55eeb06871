#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <pcl/PolygonMesh.h>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"

namespace grabcut3d::viewer {

/// The boxes and clicks one cut segments with.
struct CutRequest {
  std::vector<BoxPrompt> boxes;
  std::vector<Click> clicks;
};

/// How a cut that was not cancelled ended.
struct CutOutcome {
  std::uint64_t id = 0;  ///< start()'s number for it
  std::string error;     ///< the Error's message when it failed (then `result` is empty)
  SegmentationResult result;
  bool graph_reused = false;
  double seconds = 0.0;
};

/// Runs the viewer's cuts on a thread of its own, so that the window keeps drawing and
/// handling events while a big box is cut. The thread owns the GrabCut3DMesh (its graph cache
/// stays between cuts, as in the one-thread viewer); the GUI thread hands it requests and
/// collects outcomes. start() cancels the cut that runs (through its CancelToken) without
/// waiting for it: the thread drops the cancelled cut at its next check and takes the newest
/// request, so the GUI never blocks on a cancellation. Only the latest request's outcome is
/// ever reported. The destructor cancels the running cut and joins the thread.
class CutWorker {
 public:
  explicit CutWorker(std::shared_ptr<const pcl::PolygonMesh> mesh);
  ~CutWorker();
  CutWorker(const CutWorker&) = delete;
  CutWorker& operator=(const CutWorker&) = delete;

  /// Cancels the queued or running cut, if any, and queues this one; returns its number.
  std::uint64_t start(CutRequest request);
  /// Cancels the queued or running cut, if any; it reports nothing.
  void cancel();
  /// The stage the running cut is in (a StageListener name; empty before its first stage).
  std::string stage() const;
  /// The latest request's outcome, once, when it has finished.
  std::optional<CutOutcome> takeOutcome();
  /// Blocks until no cut is queued or running (a held cut is let go first).
  void wait();
  /// Blocks until no cut is queued or running, or the running one is held at the hold stage.
  void waitUntilSettled();
  /// For deterministic tests of "a new box while a cut runs": every cut pauses as `stage`
  /// first starts, until it is cancelled or wait() lets it go. Empty: no pause (the default).
  void holdAt(std::string stage);

 private:
  void loop();
  std::optional<CutOutcome> run(const CutRequest& request, const CancelToken& token);
  void heardStage(const std::string& stage, const CancelToken& token);

  GrabCut3DMesh grabcut_;  // used by the worker thread alone
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<CutRequest> queued_;
  std::uint64_t latest_id_ = 0;  // the number of the last request started
  CancelToken token_;            // the latest request's
  bool running_ = false;
  bool held_ = false;
  bool held_this_cut_ = false;
  bool let_go_ = false;  // wait() was called for the latest request: no more holding
  bool stopping_ = false;
  std::string stage_;
  std::string hold_stage_;
  std::optional<CutOutcome> outcome_;
  std::thread thread_;  // started by the constructor, joined by the destructor
};

}  // namespace grabcut3d::viewer
