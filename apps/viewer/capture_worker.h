#pragma once

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "capture_frame.h"
#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/parameters.h"
#include "grabcut3d/cloud/object_follower.h"

namespace grabcut3d::viewer {

/// One frame of the capture as the worker handed it over: the frame, and the object in it when
/// one is followed.
///   index    the source's frame number (from 0; a live device's has gaps where frames were
///            skipped)
///   step     the follower's step, when an object is followed (hidden: empty mask)
///   seconds  the follower's time on the frame
///   error    why following stopped on this frame (the follower's Error), else empty
struct CapturedFrame {
  std::size_t index = 0;
  std::shared_ptr<const apps::CaptureFrame> frame;
  PinholeCamera camera;
  std::optional<FollowStep> step;
  double seconds = 0.0;
  std::string error;
};

/// Reads a capture (playOpenNI2: an .oni recording, each frame once and in order, or a live
/// device in real time) and follows the object (ObjectFollower) on a thread of its own, one
/// frame at a time as the GUI thread asks, so that the window stays live while a frame is cut.
/// The thread hands over each frame (processed, when an object is followed) and then waits on
/// it: the next frame is read only after advance(). follow() segments the frame it holds with a
/// new box and follows the object from there on (a new follower: the old object is dropped);
/// stopFollowing() drops the object. After the last frame of a recording (or an error of the
/// source) the thread keeps the last frame, so a box can still be drawn on it. The destructor
/// stops the playback and joins the thread.
class CaptureWorker {
 public:
  /// `source` as playOpenNI2 takes it (a path, or a device URI, empty for the first device).
  CaptureWorker(std::string source, bool real_time, Parameters parameters, FollowParameters follow);
  ~CaptureWorker();
  CaptureWorker(const CaptureWorker&) = delete;
  CaptureWorker& operator=(const CaptureWorker&) = delete;

  /// Reads the next frame (once the one held is handed over); nothing after the last.
  void advance();
  /// Segments the frame held with `rect` (its own pixels) and follows the object from there.
  void follow(const PixelRect& rect);
  /// Drops the followed object; the frame held is handed over again without it.
  void stopFollowing();

  /// The newest frame handed over, once (an older one not taken is dropped).
  std::optional<CapturedFrame> take();
  /// True while a request is queued or a frame is read or processed.
  bool busy() const;
  /// Blocks until nothing is queued, read or processed.
  void waitUntilIdle();
  /// The source has no more frames (the end of a recording, or an error: sourceError()).
  bool ended() const;
  /// The source's error (cannot be opened, a malformed frame, a device gone), else empty.
  std::string sourceError() const;
  /// Frames the source delivered and, of those, skipped (a live device, in real time).
  std::size_t framesDelivered() const;
  std::size_t framesSkipped() const;

 private:
  void loop();
  /// Serves requests on the frame held until advance() (true) or the destructor (false).
  bool serve(std::unique_lock<std::mutex>& lock);

  std::string source_;
  bool real_time_;
  Parameters parameters_;
  FollowParameters follow_;
  std::unique_ptr<ObjectFollower> follower_;  // the worker thread's alone

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  CapturedFrame held_;       // the frame the thread holds (without its step)
  bool have_frame_ = false;  // held_ is a frame
  bool process_ = false;     // held_ is to be (re)processed and handed over
  std::optional<PixelRect> follow_request_;
  bool stop_following_ = false;
  bool advance_ = false;
  bool working_ = true;  // reading a frame or processing one (the first frame is read at once)
  bool ended_ = false;
  bool stopping_ = false;
  std::string source_error_;
  std::size_t delivered_ = 0, skipped_ = 0;
  std::optional<CapturedFrame> outcome_;
  std::thread thread_;  // started by the constructor, joined by the destructor
};

}  // namespace grabcut3d::viewer
