#include "cut_worker.h"

#include <chrono>
#include <new>
#include <utility>

#include <pcl/PointIndices.h>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d::viewer {

CutWorker::CutWorker(std::shared_ptr<const pcl::PolygonMesh> mesh) {
  // No whole-mesh graph: each box builds its own region's graph (GrabCut3DMesh's default), so
  // a big scan opens at the cost of reading and drawing it.
  grabcut_.setInputMesh(std::move(mesh));
  thread_ = std::thread([this] { loop(); });
}

CutWorker::~CutWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    token_.cancel();
  }
  changed_.notify_all();
  thread_.join();
}

std::uint64_t CutWorker::start(CutRequest request) {
  std::uint64_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    token_.cancel();
    token_ = CancelToken();
    queued_ = std::move(request);
    outcome_.reset();
    held_ = false;  // the held cut is cancelled: waitUntilSettled waits for the new one
    let_go_ = false;
    id = ++latest_id_;
  }
  changed_.notify_all();
  return id;
}

void CutWorker::cancel() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    token_.cancel();
    queued_.reset();
    outcome_.reset();
    held_ = false;
    ++latest_id_;  // whatever the running cut ends with is not reported
  }
  changed_.notify_all();
}

std::string CutWorker::stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

std::optional<CutOutcome> CutWorker::takeOutcome() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<CutOutcome> outcome = std::move(outcome_);
  outcome_.reset();
  return outcome;
}

void CutWorker::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  let_go_ = true;
  changed_.notify_all();
  changed_.wait(lock, [&] { return !queued_ && !running_; });
}

void CutWorker::waitUntilSettled() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (!queued_ && !running_) || held_; });
}

void CutWorker::holdAt(std::string stage) {
  std::lock_guard<std::mutex> lock(mutex_);
  hold_stage_ = std::move(stage);
}

void CutWorker::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || queued_; });
    if (stopping_) return;
    const CutRequest request = std::move(*queued_);
    queued_.reset();
    const std::uint64_t id = latest_id_;
    const CancelToken token = token_;
    running_ = true;
    held_this_cut_ = false;
    stage_.clear();
    lock.unlock();
    std::optional<CutOutcome> outcome = run(request, token);
    lock.lock();
    running_ = false;
    // A cut that finished just as a newer request came in is stale: only the latest counts.
    if (outcome && id == latest_id_) {
      outcome->id = id;
      outcome_ = std::move(outcome);
    }
    changed_.notify_all();
  }
}

std::optional<CutOutcome> CutWorker::run(const CutRequest& request, const CancelToken& token) {
  CutOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  grabcut_.setBoxes(request.boxes);
  grabcut_.setClicks(request.clicks);
  grabcut_.setCancelToken(token);
  grabcut_.setStageListener([this, token](const std::string& stage) { heardStage(stage, token); });
  try {
    pcl::PointIndices object_faces;
    grabcut_.segment(object_faces);
    outcome.result = grabcut_.getResult();
    outcome.graph_reused = grabcut_.getGraphReused();
  } catch (const Cancelled&) {
    return std::nullopt;
  } catch (const Error& error) {
    outcome.error = error.what();
  } catch (const std::bad_alloc&) {
    outcome.error = "out of memory";
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

void CutWorker::heardStage(const std::string& stage, const CancelToken& token) {
  std::unique_lock<std::mutex> lock(mutex_);
  stage_ = stage;
  if (held_this_cut_ || hold_stage_.empty() || stage != hold_stage_) return;
  held_this_cut_ = true;  // the stage repeats with each iteration: one pause per cut
  held_ = true;
  changed_.notify_all();
  // Cancelling (start(), cancel(), the destructor) or wait() lets the cut go; a cancelled cut
  // then stops at the stage check right after this listener returns.
  changed_.wait(lock, [&] { return token.cancelled() || let_go_ || stopping_; });
  held_ = false;
  changed_.notify_all();
}

}  // namespace grabcut3d::viewer
