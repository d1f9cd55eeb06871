// grabcut3d_viewer --capture: a depth capture frame by frame, a box dragged on it, the object
// followed.

#include "capture_viewer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <vtkActor2D.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkImageMapper.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "box_style.h"
#include "capture_frame.h"
#include "capture_worker.h"
#include "event_log.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/viewer/scene_view.h"
#include "text_overlay.h"

namespace grabcut3d::viewer {
namespace {

constexpr const char* kHelpLine =
    "drag a box  space play/pause  n next  r drop  s save  h help  q quit";
constexpr const char* kFullHelp =
    "left drag   draw a box on the frame: the object in it is segmented on release and\n"
    "            followed through the next frames (a new box replaces the object; b is\n"
    "            accepted too, as in the scene view)\n"
    "space       play / pause (a recording plays at --fps frames a second at most, and each\n"
    "            frame is shown once it is processed; it stops on its last frame)\n"
    "n           pause and show the next frame\n"
    "r           drop the object (the frames play on without it)\n"
    "s           save the frame's object: DIR/frame_N.object.ply, frame_N.object.pcd,\n"
    "            frame_N.labels.txt, frame_N.png, frame_N.report.json (DIR: --out)\n"
    "h           this help       q   quit";

class CaptureViewer {
 public:
  CaptureViewer(CaptureWorker& worker, const CaptureViewerOptions& options, bool live)
      : worker_(worker), input_(options.input), out_(options.out), live_(live) {
    playing_ = !options.paused;
    frame_period_ = live || options.fps <= 0 ? 0.0 : 1.0 / options.fps;
    window_->AddRenderer(renderer_);
    renderer_->SetBackground(0.1, 0.1, 0.1);
    image_mapper_->SetInputData(image_);
    // RGB bytes as they are: window 255 around level 127.5.
    image_mapper_->SetColorWindow(255.0);
    image_mapper_->SetColorLevel(127.5);
    image_actor_->SetMapper(image_mapper_);
    renderer_->AddActor2D(image_actor_);
    addTextOverlays(renderer_, status_, help_);
  }

  vtkRenderWindow* window() { return window_; }

  void attach(vtkRenderWindowInteractor* interactor) {
    style_->SetDefaultRenderer(renderer_);
    style_->setOverlayRenderer(renderer_);
    style_->arm(true);  // a left drag draws a box, always
    style_->on_box = [this](const PixelRect& rect) { onBox(rect); };
    style_->on_key = [this](char key, const char* symbol) { return onKey(key, symbol); };
    interactor->SetInteractorStyle(style_);
  }

  /// The GUI thread collects the worker's frames and asks for the next one on a 10 ms timer
  /// (after the interactor's Initialize: the timer needs its event loop).
  void startPolling(vtkRenderWindowInteractor* interactor) {
    interactor->AddObserver(vtkCommand::TimerEvent, this, &CaptureViewer::onTimer, 1.0f);
    poll_timer_ = interactor->CreateRepeatingTimer(10);
  }

  /// Replays `log` deterministically: before each event the worker is let finish what it
  /// does (the frame it reads or processes), and each TimerEvent of the log is one tick of
  /// the play clock: a playing capture advances one frame (whatever the time between them).
  /// Then the last request is finished too.
  void replay(vtkRenderWindowInteractor* interactor, const std::string& log) {
    replaying_ = true;
    const unsigned long observer = interactor->AddObserver(
        vtkCommand::AnyEvent, this, &CaptureViewer::beforeReplayedEvent, 2.0f);
    replayEventLog(interactor, log);
    interactor->RemoveObserver(observer);
    replaying_ = false;
    worker_.waitUntilIdle();
    collect();
    render();
  }

  /// Shows a frame the worker handed over: its picture with the object and box, the status.
  void show(CapturedFrame frame) {
    const bool new_frame = !shown_ || shown_->index != frame.index;
    shown_ = std::move(frame);
    const CapturedFrame& shown = *shown_;
    if (new_frame) {
      shown_at_.push_back(std::chrono::steady_clock::now());
      if (shown_at_.size() > 10) shown_at_.pop_front();
    }
    const std::optional<PixelRect> box =
        shown.step ? std::optional<PixelRect>(shown.step->box.rect) : std::nullopt;
    const std::vector<std::uint8_t> no_object;
    apps::frameOverlay(*shown.frame, shown.step ? shown.step->cut.mask : no_object, box)
        .copyTo(image_);
    image_mapper_->Modified();
    if (!shown.error.empty()) {
      message_ = "frame " + std::to_string(shown.index) + ": " + shown.error +
                 " (following stopped: drag a new box)";
      std::cerr << "grabcut3d_viewer: " << input_ << " frame " << shown.index << ": " << shown.error
                << "\n";
    } else if (shown.step) {
      std::ostringstream line;
      line << "frame " << shown.index << ": object " << objectPixels() << " pixels, ";
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.3f s", shown.seconds);
      line << seconds;
      if (shown.step->hidden) line << " (hidden: " << shown.step->reason << ")";
      std::cout << line.str() << "\n";
      message_.clear();
    }
  }

  void refresh() {
    const int* size = window_->GetSize();
    if (shown_) image_actor_->SetPosition(0, size[1] - int(shown_->frame->height));
    help_->SetDisplayPosition(10, size[1] - 10);
    help_->SetInput(full_help_ ? kFullHelp : kHelpLine);
    status_->SetInput(statusLine().c_str());
  }

  void render() {
    refresh();
    window_->Render();
  }

 private:
  std::int64_t objectPixels() const {
    std::int64_t pixels = 0;
    if (shown_ && shown_->step)
      for (std::uint8_t label : shown_->step->cut.mask) pixels += label != 0;
    return pixels;
  }

  std::string statusLine() const {
    if (!shown_) return "no frame";
    std::ostringstream text;
    text << "frame " << shown_->index;
    if (shown_->step) {
      text << " | object " << objectPixels() << " pixels";
      if (shown_->step->hidden) text << " (hidden)";
      text << " | " << int(shown_->seconds * 1000.0 + 0.5) << " ms";
    }
    if (shown_at_.size() >= 2) {
      const double span =
          std::chrono::duration<double>(shown_at_.back() - shown_at_.front()).count();
      if (span > 0) {
        char rate[32];
        std::snprintf(rate, sizeof rate, "%.1f", double(shown_at_.size() - 1) / span);
        text << " | " << rate << " frames/s";
      }
    }
    if (live_ && worker_.framesSkipped() > 0)
      text << " | " << worker_.framesSkipped() << " skipped";
    if (worker_.ended() && !worker_.busy())
      text << (worker_.sourceError().empty() ? " | end of the recording"
                                             : " | stopped: " + worker_.sourceError());
    else
      text << (playing_ ? " | playing" : " | paused");
    if (!message_.empty())
      text << "\n" << message_;
    else if (!shown_->step)
      text << "\ndrag a box around an object";
    return text.str();
  }

  /// Shows the worker's newest frame, if it has one; true when it did.
  bool collect() {
    std::optional<CapturedFrame> frame = worker_.take();
    if (!frame) return false;
    show(std::move(*frame));
    if (worker_.ended() && !reported_end_ && !worker_.busy()) reportEnd();
    return true;
  }

  void reportEnd() {
    reported_end_ = true;
    if (!worker_.sourceError().empty())
      std::cerr << "grabcut3d_viewer: " << worker_.sourceError() << "\n";
    else
      std::cout << "end of the recording at frame " << (shown_ ? shown_->index : 0) << "\n";
  }

  /// The next frame, when playing, once the one shown is processed and its time has come.
  void advanceIfDue(bool ignore_clock) {
    if (!playing_ || worker_.busy() || worker_.ended()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!ignore_clock && std::chrono::duration<double>(now - last_advance_).count() < frame_period_)
      return;
    last_advance_ = now;
    worker_.advance();
  }

  /// True (the event is not passed on to the style) for the poll timer and replayed timer
  /// events: the trackball style would replay its last motion on them.
  bool onTimer(vtkObject*, unsigned long, void* timer_id) {
    if (!timer_id) {  // a replayed TimerEvent: one tick of the play clock
      if (replaying_) advanceIfDue(true);
      return true;
    }
    if (*static_cast<int*>(timer_id) != poll_timer_) return false;
    const bool shown = collect();
    if (!reported_end_ && worker_.ended() && !worker_.busy()) {
      reportEnd();
      render();
    }
    advanceIfDue(false);
    if (shown) render();
    return true;
  }

  void beforeReplayedEvent(vtkObject*, unsigned long event, void*) {
    if (event == vtkCommand::RenderEvent) return;
    worker_.waitUntilIdle();
    if (collect()) render();
  }

  void onBox(const PixelRect& rect) {
    style_->arm(true);
    if (!shown_) return;
    if (rect.u_max - rect.u_min < 2 || rect.v_max - rect.v_min < 2) {
      message_ = "box too small: drag a larger rectangle";
      return;
    }
    try {
      const BoxPrompt box =
          apps::frameBox(input_ + " frame " + std::to_string(shown_->index), shown_->camera, rect);
      worker_.follow(box.rect);
      message_ = "segmenting the box " + apps::rectText(box.rect) + "...";
      std::cout << "box " << apps::rectText(box.rect) << " on frame " << shown_->index << "\n";
    } catch (const Error& error) {
      message_ = error.what();
    }
  }

  bool onKey(char key, const char* symbol) {
    const std::string name = symbol ? symbol : "";
    if (key == ' ' || name == "space") {
      playing_ = !playing_;
    } else if (key == 27) {
      style_->arm(true);  // Esc cancels a drag; the next drag draws a box again
    } else {
      switch (key) {
        case 'b':
          style_->arm(true);
          break;
        case 'n':
          playing_ = false;
          if (!worker_.ended()) worker_.advance();
          break;
        case 'r':
          worker_.stopFollowing();
          message_ = "object dropped: drag a box around an object";
          break;
        case 's':
          save();
          break;
        case 'h':
          full_help_ = !full_help_;
          break;
        case 'q':
        case 'e':
          return false;  // BoxStyle quits
        default:
          return true;  // swallow VTK's other keys
      }
    }
    render();
    return true;
  }

  /// Saves the frame shown with its object, as grabcut3d capture saves a frame, and its report.
  void save() {
    if (!shown_ || !shown_->step) {
      message_ = "nothing to save: drag a box around an object first";
      return;
    }
    const CapturedFrame& frame = *shown_;
    try {
      std::error_code error;
      std::filesystem::create_directories(out_, error);
      if (!std::filesystem::is_directory(out_))
        throw Error(out_ + ": cannot create the output folder");
      Stopwatch watch;
      apps::writeFrameOutputs(out_, frame.index, *frame.frame, *frame.step);
      const double write_seconds = watch.lap();
      const std::string name = input_ + " frame " + std::to_string(frame.index);
      nlohmann::json report = apps::captureReport(input_, frame.step->box.rect, true);
      report["frames"].push_back(apps::frameReport(frame.index, name, *frame.frame, *frame.step,
                                                   frame.seconds, 0.0, write_seconds));
      const std::string stem = out_ + "/frame_" + std::to_string(frame.index);
      writeTextFileAtomically(stem + ".report.json", report.dump(2) + "\n");
      message_ = "saved frame_" + std::to_string(frame.index) +
                 ".object.ply, .object.pcd, .labels.txt, .png, .report.json in " + out_;
      std::cout << message_ << "\n";
    } catch (const Error& error) {
      message_ = std::string("error: ") + error.what();
      std::cerr << "grabcut3d_viewer: " << error.what() << "\n";
    }
  }

  CaptureWorker& worker_;
  std::string input_, out_;
  bool live_;
  bool playing_ = true;
  bool replaying_ = false;
  bool reported_end_ = false;
  bool full_help_ = false;
  double frame_period_ = 0.0;
  std::chrono::steady_clock::time_point last_advance_;
  std::deque<std::chrono::steady_clock::time_point> shown_at_;
  std::optional<CapturedFrame> shown_;
  std::string message_;
  int poll_timer_ = -1;
  vtkNew<vtkRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkImageData> image_;
  vtkNew<vtkImageMapper> image_mapper_;
  vtkNew<vtkActor2D> image_actor_;
  vtkNew<vtkTextActor> status_, help_;
  vtkNew<BoxStyle> style_;
};

}  // namespace

int runCaptureViewer(const CaptureViewerOptions& options) {
  const std::optional<std::string> source = apps::openNI2Source(options.input);
  if (!source)
    throw Error(options.input +
                ": not a capture; --capture takes an OpenNI2 recording (.oni) or openni2:[URI]");
  const bool live = options.input.rfind("openni2:", 0) == 0;
  if (!live) requireReadableFile(options.input);
  std::optional<PixelRect> rect;
  if (!options.rect.empty()) rect = apps::parseRect(options.rect);
  if (!options.replay.empty()) requireReadableFile(options.replay);

  // The first frame (and the first box's object) before the window opens: a capture that
  // cannot be read, or a box that does not fit, exits with nothing written.
  CaptureWorker worker(*source, live, Parameters{}, FollowParameters{});
  worker.waitUntilIdle();
  std::optional<CapturedFrame> first = worker.take();
  if (!first) {
    const std::string error = worker.sourceError();
    throw Error(error.empty() ? options.input + ": the capture has no frame" : error);
  }
  if (rect) {
    const std::string name = options.input + " frame " + std::to_string(first->index);
    apps::frameBox(name, first->camera, *rect);
    worker.follow(*rect);
    worker.waitUntilIdle();
    first = worker.take();
    if (!first->error.empty()) throw Error(name + ": " + first->error);
    if (first->step->cut.segmentation.initial_foreground == 0)
      throw Error(name + ": no surface of the frame lies inside the box " + apps::rectText(*rect));
  }
  requireDisplay();

  const int width = int(first->frame->width), height = int(first->frame->height);
  std::cout << options.input << ": " << width << " x " << height << " frames"
            << (apps::hasColour(*first->frame) ? "" : " without colour (shaded by depth)") << "\n";
  CaptureViewer viewer(worker, options, live);
  viewer.show(std::move(*first));
  vtkRenderWindow* window = viewer.window();
  window->SetWindowName(("grabcut3d viewer: " + options.input).c_str());
  window->SetMultiSamples(0);
  if (options.exit_after && options.replay.empty()) window->SetOffScreenRendering(1);
  window->SetSize(width, height);

  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  viewer.attach(interactor);
  interactor->Initialize();
  viewer.startPolling(interactor);
  viewer.render();

  if (!options.replay.empty()) {
    viewer.replay(interactor, options.replay);
    std::cout << "replayed " << options.replay << "\n";
  }
  if (!options.screenshot.empty()) {
    viewer.render();
    writeWindowPNG(window, options.screenshot);
    std::cout << "screenshot written to " << options.screenshot << "\n";
  }
  if (!options.exit_after) {
    if (options.record.empty()) {
      interactor->Start();
    } else {
      recordSession(interactor, options.record);
      std::cout << "events recorded to " << options.record << "\n";
    }
  }
  if (live) {
    // A live device's grabber is stopped but never destroyed (playOpenNI2): leave without
    // OpenNI2's teardown at exit, as grabcut3d capture does.
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(0);
  }
  return 0;
}

}  // namespace grabcut3d::viewer
