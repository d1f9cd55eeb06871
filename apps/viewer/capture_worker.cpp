#include "capture_worker.h"

#include <exception>
#include <utility>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/cloud/oni_recording.h"

namespace grabcut3d::viewer {

CaptureWorker::CaptureWorker(std::string source, bool real_time, Parameters parameters,
                             FollowParameters follow)
    : source_(std::move(source)),
      real_time_(real_time),
      parameters_(std::move(parameters)),
      follow_(follow),
      thread_([this] { loop(); }) {}

CaptureWorker::~CaptureWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void CaptureWorker::advance() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    advance_ = true;
  }
  changed_.notify_all();
}

void CaptureWorker::follow(const PixelRect& rect) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    follow_request_ = rect;
    stop_following_ = false;
  }
  changed_.notify_all();
}

void CaptureWorker::stopFollowing() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    follow_request_.reset();
    stop_following_ = true;
  }
  changed_.notify_all();
}

std::optional<CapturedFrame> CaptureWorker::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<CapturedFrame> outcome = std::move(outcome_);
  outcome_.reset();
  return outcome;
}

bool CaptureWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return working_ || process_ || follow_request_ || stop_following_ || (advance_ && !ended_);
}

void CaptureWorker::waitUntilIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] {
    return !(working_ || process_ || follow_request_ || stop_following_ || (advance_ && !ended_));
  });
}

bool CaptureWorker::ended() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ended_;
}

std::string CaptureWorker::sourceError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return source_error_;
}

std::size_t CaptureWorker::framesDelivered() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return delivered_;
}

std::size_t CaptureWorker::framesSkipped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return skipped_;
}

bool CaptureWorker::serve(std::unique_lock<std::mutex>& lock) {
  std::string follow_error;
  while (true) {
    if (stopping_) return false;
    if (stop_following_) {
      stop_following_ = false;
      follower_.reset();
      process_ = have_frame_;
    }
    if (follow_request_) {
      const PixelRect rect = *follow_request_;
      follow_request_.reset();
      try {
        follower_ = std::make_unique<ObjectFollower>(rect, parameters_, follow_);
      } catch (const Error& error) {
        follower_.reset();
        follow_error = error.what();
      }
      process_ = have_frame_;
    }
    if (process_) {
      process_ = false;
      working_ = true;
      CapturedFrame frame = held_;
      frame.error = std::move(follow_error);
      follow_error.clear();
      lock.unlock();
      if (follower_) {
        Stopwatch watch;
        try {
          frame.step = follower_->next(*frame.frame, frame.camera);
        } catch (const Error& error) {
          frame.error = error.what();
          follower_.reset();  // following stops; a new box starts it again
        }
        frame.seconds = watch.lap();
      }
      lock.lock();
      working_ = false;
      outcome_ = std::move(frame);
      changed_.notify_all();
      continue;
    }
    if (advance_) {
      advance_ = false;
      if (!ended_) {
        working_ = true;
        return true;
      }
      changed_.notify_all();
      continue;
    }
    changed_.notify_all();
    changed_.wait(lock);
  }
}

void CaptureWorker::loop() {
  std::string error;
  try {
    OpenNI2Playback playback;
    playback.real_time = real_time_;
    playOpenNI2(
        source_,
        [&](std::size_t index, const apps::CaptureFrame& cloud, const PinholeCamera& camera) {
          auto frame = std::make_shared<const apps::CaptureFrame>(cloud);
          std::unique_lock<std::mutex> lock(mutex_);
          delivered_ = playback.frames_delivered;
          skipped_ = playback.frames_skipped;
          held_ = CapturedFrame{index, std::move(frame), camera, std::nullopt, 0.0, ""};
          have_frame_ = true;
          process_ = true;
          working_ = false;
          return serve(lock);
        },
        &playback);
    std::lock_guard<std::mutex> lock(mutex_);
    delivered_ = playback.frames_delivered;
    skipped_ = playback.frames_skipped;
  } catch (const std::exception& failure) {
    error = failure.what();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  source_error_ = error;
  ended_ = true;
  working_ = false;
  changed_.notify_all();
  serve(lock);
}

}  // namespace grabcut3d::viewer
