// grabcut3d_viewer: turn a scene around, draw boxes on it, see the object, save it.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <boost/program_options.hpp>

#include "box_style.h"
#include "capture_viewer.h"
#include "command_line.h"
#include "cut_worker.h"
#include "event_log.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/viewer/scene_view.h"
#include "grabcut3d/viewer/vtk_camera.h"
#include "progress.h"
#include "text_overlay.h"

namespace grabcut3d::viewer {
namespace {

namespace po = boost::program_options;

constexpr const char* kHelpLine =
    "b box  o/x object/background clicks  u undo  r reset  d depth  s save  c fit  h help  q quit";
constexpr const char* kFullHelp =
    "mouse (navigation): left drag rotates, shift + left or middle drag pans,\n"
    "                    right drag or wheel zooms, ctrl + left drag spins\n"
    "b   box mode: the next left drag draws a rectangle; on release the object is\n"
    "    segmented from all boxes drawn (turn the scene and press b again: they intersect);\n"
    "    the window stays live while it is cut, and a box drawn meanwhile replaces it\n"
    "o   object-click mode: each left click (no drag) marks the surface under it as object;\n"
    "    x   background-click mode: each left click marks it as background. After each click\n"
    "    the object is segmented again (the face hit and a small disc around it keep the\n"
    "    click's label; the graph is reused). Press o / x again or Esc to leave the mode;\n"
    "    the middle button and the wheel still navigate. (Modifier clicks are not used: shift\n"
    "    and ctrl + left drag are VTK's pan and spin, and alt + drag moves windows.)\n"
    "Esc leave box or click mode\n"
    "u   remove the last click, else the last box      r   remove all boxes and clicks\n"
    "d   depth range on/off: each box keeps only what lies within the depth span of the\n"
    "    surface it saw when drawn (plus 10%)\n"
    "s   save DIR/object.ply, DIR/object.labels.txt, DIR/object.prompt.json (DIR: --out;\n"
    "    the prompt holds the boxes and the clicks; during a cut, once it is done)\n"
    "    (grabcut3d segment --prompt DIR/object.prompt.json gives the same labels)\n"
    "c   view the whole scene       h   this help       q   quit";

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", value);
  return text;
}

struct DrawnBox {
  BoxPrompt box;  // without depth
  std::optional<std::pair<double, double>> visible_depth;
};

/// What the user has asked for: the boxes as drawn, the clicks, the depth switch.
struct EditState {
  std::vector<DrawnBox> boxes;
  std::vector<Click> clicks;
  bool depth_mode = false;

  std::vector<BoxPrompt> effectiveBoxes() const {
    std::vector<BoxPrompt> effective;
    for (const DrawnBox& drawn : boxes) {
      effective.push_back(drawn.box);
      if (depth_mode) effective.back().depth = drawn.visible_depth;
    }
    return effective;
  }
};

/// The cut the worker runs for an edit, until its outcome comes back.
struct PendingCut {
  std::uint64_t id = 0;  // CutWorker::start's
  EditState state;       // shown once the cut is done
  /// When the edit drew a box: the state it drew it on. A box drawn during the cut goes there
  /// too, replacing this one (the user drew again rather than wait).
  std::optional<EditState> box_drawn_on;
  std::string empty_message;  // said when the boxes hold no face (the edit is dropped)
  std::string status;         // "segmenting ...", before the stage's words
};

class Viewer {
 public:
  Viewer(std::shared_ptr<pcl::PolygonMesh> mesh, std::string out_dir)
      : mesh_(std::move(mesh)),
        worker_(mesh_),
        view_(polyDataFromPolygonMesh(*mesh_)),
        out_(std::move(out_dir)) {
    window_->AddRenderer(view_.renderer());
    addTextOverlays(view_.renderer(), status_, help_);
    message_ =
        std::to_string(view_.numFaces()) + " faces: press b and drag a rectangle around an object";
    std::cout << view_.numFaces() << " faces\n";
  }

  vtkRenderWindow* window() { return window_; }
  SceneView& view() { return view_; }
  vtkCamera* camera() { return view_.renderer()->GetActiveCamera(); }
  CutWorker& worker() { return worker_; }

  void attach(vtkRenderWindowInteractor* interactor) {
    style_->SetDefaultRenderer(view_.renderer());
    style_->setOverlayRenderer(view_.renderer());
    style_->on_box = [this](const PixelRect& rect) { guarded([&] { addBox(rect); }); };
    style_->on_click = [this](const Eigen::Vector2d& pixel, bool object) {
      guarded([&] { addClick(pixel, object); });
    };
    style_->on_key = [this](char key, const char*) { return onKey(key); };
    interactor->SetInteractorStyle(style_);
  }

  /// The GUI thread looks for the worker's outcome and stage ten times a second (after the
  /// interactor's Initialize: the timer needs its event loop).
  void startPolling(vtkRenderWindowInteractor* interactor) {
    interactor->AddObserver(vtkCommand::TimerEvent, this, &Viewer::onTimer, 1.0f);
    poll_timer_ = interactor->CreateRepeatingTimer(100);
  }

  /// Replays `log` as if a user made its events, one at a time: before each event the running
  /// cut is let finish (or reach the hold stage, see CutWorker::holdAt), so a replay gives the
  /// same results however fast the machine; then it finishes the last cut.
  void replay(vtkRenderWindowInteractor* interactor, const std::string& log) {
    const unsigned long observer =
        interactor->AddObserver(vtkCommand::AnyEvent, this, &Viewer::beforeReplayedEvent, 1.0f);
    replayEventLog(interactor, log);
    interactor->RemoveObserver(observer);
    finishCut();
  }

  /// Boxes and clicks from a prompt file (their depth ranges as given), cut before the window
  /// opens: an error or an empty box throws.
  void setPrompt(const std::vector<BoxPrompt>& boxes, const std::vector<Click>& clicks) {
    EditState state;
    for (const BoxPrompt& box : boxes) state.boxes.push_back({box, box.depth});
    state.clicks = clicks;
    state.depth_mode = !boxes.empty() && boxes.front().depth.has_value();
    requestCut(std::move(state), "");
    worker_.wait();
    const std::optional<CutOutcome> outcome = worker_.takeOutcome();
    if (!outcome) return;  // no box: nothing was cut
    if (!outcome->error.empty()) throw Error(outcome->error);
    if (outcome->result.initial_foreground == 0)
      throw Error("no face of the scene lies inside the box(es) of the prompt");
    showCut(*outcome);
  }

  void refresh() {
    const int* size = window_->GetSize();
    help_->SetDisplayPosition(10, size[1] - 10);
    std::string help =
        std::string(kHelpLine) + "  [depth " + (latest().depth_mode ? "on" : "off") + "]";
    if (style_->armed()) help = "BOX MODE: drag a rectangle (Esc cancels)\n" + help;
    if (style_->clickMode() == BoxStyle::ClickMode::Object)
      help = "OBJECT CLICKS: left click on the object (o or Esc leaves)\n" + help;
    if (style_->clickMode() == BoxStyle::ClickMode::Background)
      help = "BACKGROUND CLICKS: left click on what is not the object (x or Esc leaves)\n" + help;
    if (full_help_) help += "\n\n" + std::string(kFullHelp);
    help_->SetInput(help.c_str());
    status_->SetInput(message_.c_str());
  }

  void render() {
    refresh();
    window_->Render();
  }

  /// Blocks until the running cut, if any, is done (a held one is let go) and shows it.
  void finishCut() {
    if (!pending_) return;
    worker_.wait();
    collectCut();
  }

 private:
  template <typename Action>
  void guarded(Action action) {
    try {
      collectCut();  // a cut that is done is shown before the next action builds on it
      action();
    } catch (const Error& error) {
      message_ = std::string("error: ") + error.what();
      std::cerr << "grabcut3d_viewer: " << error.what() << "\n";
    }
    render();
  }

  bool onKey(char key) {
    switch (key) {
      case 'b':
        style_->arm(!style_->armed());
        break;
      case 'o':
      case 'x': {
        const auto mode =
            key == 'o' ? BoxStyle::ClickMode::Object : BoxStyle::ClickMode::Background;
        style_->setClickMode(style_->clickMode() == mode ? BoxStyle::ClickMode::None : mode);
        break;
      }
      case 27:  // Esc left box or click mode
        break;
      case 'u':
        guarded([&] { undo(); });
        return true;
      case 'r':
        guarded([&] { reset(); });
        return true;
      case 'd':
        guarded([&] { toggleDepth(); });
        return true;
      case 's':
        guarded([&] { save(); });
        return true;
      case 'c':
        view_.fitView();
        break;
      case 'h':
        full_help_ = !full_help_;
        break;
      case 'q':
      case 'e':
        // A save asked for during the cut is kept; any other running cut is cancelled by the
        // worker's destructor as the viewer closes.
        if (save_when_done_) guarded([&] { finishCut(); });
        return false;  // BoxStyle quits
      default:
        return true;  // swallow VTK's other keys
    }
    render();
    return true;
  }

  /// The state the next edit applies to: the running cut's, else the one shown.
  const EditState& latest() const { return pending_ ? pending_->state : shown_; }

  /// Hands `state` to the worker, cancelling the cut that runs (`state` was built on it, or
  /// replaces its box); with no box, shows the empty state at once. `box_drawn_on`: the state
  /// a newly drawn box was added to.
  void requestCut(EditState state, std::string empty_message,
                  std::optional<EditState> box_drawn_on = std::nullopt) {
    if (pending_) std::cout << "cancelled the running cut\n";
    const std::vector<BoxPrompt> boxes = state.effectiveBoxes();
    if (boxes.empty()) {
      worker_.cancel();
      pending_.reset();
      shown_ = std::move(state);
      labels_.clear();
      view_.setLabels({});
      view_.setBoxes({});
      message_ = "no box: press b and drag a rectangle around an object";
      saveIfAsked();  // the cut it waited for is cancelled
      return;
    }
    PendingCut cut;
    cut.id = worker_.start({boxes, state.clicks});
    cut.state = std::move(state);
    cut.box_drawn_on = std::move(box_drawn_on);
    cut.empty_message = std::move(empty_message);
    cut.status = "segmenting " + std::to_string(view_.numFaces()) + " faces with " +
                 std::to_string(boxes.size()) + " box(es)...";
    message_ = cut.status;
    pending_ = std::move(cut);
    last_status_render_ = std::chrono::steady_clock::now();
  }

  /// Shows the pending cut's outcome: its labels and state when it found an object, else the
  /// state shown before (the edit is dropped) and why. Then a save asked for meanwhile.
  void showCut(const CutOutcome& outcome) {
    PendingCut cut = std::move(*pending_);
    pending_.reset();
    const SegmentationResult& result = outcome.result;
    if (!outcome.error.empty()) {
      message_ = "error: " + outcome.error;
      std::cerr << "grabcut3d_viewer: " << outcome.error << "\n";
    } else if (result.initial_foreground == 0) {
      message_ = cut.empty_message;
    } else {
      shown_ = std::move(cut.state);
      labels_ = result.labels;
      view_.setLabels(labels_);
      view_.setBoxes(shown_.effectiveBoxes());
      message_ = summary(outcome);
      std::cout << message_ << "\n";
    }
    saveIfAsked();
  }

  /// The save that s asked for during a cut, now that no cut runs.
  void saveIfAsked() {
    if (!save_when_done_) return;
    save_when_done_ = false;
    guarded([&] { save(); });
  }

  std::string summary(const CutOutcome& outcome) const {
    const SegmentationResult& result = outcome.result;
    const std::size_t boxes = shown_.boxes.size(), clicks = shown_.clicks.size();
    std::ostringstream text;
    text << boxes << (boxes == 1 ? " box" : " boxes") << (shown_.depth_mode ? " (depth)" : "")
         << (clicks == 0 ? ""
                         : " + " + std::to_string(clicks) + (clicks == 1 ? " click" : " clicks"))
         << (clicks == 0            ? ""
             : outcome.graph_reused ? " (graph reused)"
                                    : "")
         << " | in the box: " << result.initial_foreground << " | object: " << result.object_nodes
         << " faces | " << result.iterations
         << (result.iterations == 1 ? " iteration | " : " iterations | ")
         << seconds(outcome.seconds)
         << (result.fallback.empty() ? "" : " | fallback: " + result.fallback);
    return text.str();
  }

  /// Shows the worker's outcome, if it has one for the pending cut; true when it did.
  bool collectCut() {
    const std::optional<CutOutcome> outcome = worker_.takeOutcome();
    if (!outcome || !pending_ || outcome->id != pending_->id) return false;
    showCut(*outcome);
    return true;
  }

  /// True (the event is not passed on) for the poll timer: the trackball style would replay
  /// its last rotation on every timer event during a drag.
  bool onTimer(vtkObject*, unsigned long, void* timer_id) {
    if (!timer_id || *static_cast<int*>(timer_id) != poll_timer_) return false;
    if (collectCut()) {
      render();
      return true;
    }
    if (!pending_) return true;
    // The status line follows the cut's stages, redrawn at most once a second: a redraw of a
    // big scene costs a good part of a second under software rendering.
    const std::string stage = worker_.stage();
    const std::string text =
        stage.empty() ? pending_->status : pending_->status + " " + apps::stageWords(stage);
    const auto now = std::chrono::steady_clock::now();
    if (text == message_ || now - last_status_render_ < std::chrono::seconds(1)) return true;
    message_ = text;
    render();
    last_status_render_ = now;
    return true;
  }

  void beforeReplayedEvent(vtkObject*, unsigned long event, void*) {
    if (event == vtkCommand::RenderEvent || event == vtkCommand::TimerEvent || !pending_) return;
    worker_.waitUntilSettled();
    if (collectCut()) render();
  }

  void addBox(const PixelRect& rect) {
    if (rect.u_max - rect.u_min < 2 || rect.v_max - rect.v_min < 2) {
      message_ = "box too small: press b and drag a larger rectangle";
      return;
    }
    const int* size = window_->GetSize();
    DrawnBox drawn{boxPromptFromVtkCamera(camera(), size[0], size[1], rect), std::nullopt};
    validateBoxPrompt(drawn.box, latest().boxes.size());
    drawn.visible_depth = view_.visibleDepthRange(window_, rect);
    // A box drawn while a new box is cut replaces that box (its cut is cancelled).
    const EditState drawn_on =
        pending_ && pending_->box_drawn_on ? *pending_->box_drawn_on : latest();
    EditState state = drawn_on;
    state.boxes.push_back(drawn);
    requestCut(std::move(state), "no face inside all boxes: the box was dropped", drawn_on);
  }

  void addClick(const Eigen::Vector2d& pixel, bool object) {
    EditState state = latest();
    if (state.boxes.empty()) {
      message_ = "draw a box first (b), then click to correct the result";
      return;
    }
    const int* size = window_->GetSize();
    Click click{pinholeFromVtkCamera(camera(), size[0], size[1]), pixel, object};
    validateClick(click, state.clicks.size());
    state.clicks.push_back(click);  // a click whose ray hits no face fails its cut: dropped
    requestCut(std::move(state), "no face inside all boxes");
  }

  void undo() {
    EditState state = latest();
    if (!state.clicks.empty()) {
      state.clicks.pop_back();
    } else if (!state.boxes.empty()) {
      state.boxes.pop_back();
    } else {
      message_ = "no box to remove";
      return;
    }
    requestCut(std::move(state), "cannot remove the box");
  }

  void reset() {
    EditState state = latest();
    state.boxes.clear();
    state.clicks.clear();
    requestCut(std::move(state), "");
  }

  void toggleDepth() {
    EditState state = latest();
    state.depth_mode = !state.depth_mode;
    requestCut(std::move(state), "no face within the depth ranges: depth range left off");
  }

  /// Saves what is shown; during a cut, what it shows once it is done (the window stays live).
  void save() {
    if (pending_) {
      save_when_done_ = true;
      message_ = pending_->status + " (s: saving once the cut is done)";
      return;
    }
    if (labels_.empty()) {
      message_ = "nothing to save: draw a box first";
      return;
    }
    const std::string stem = out_ + "/object";
    writeLabels(stem + ".labels.txt", labels_);
    saveMeshPLY(stem + ".ply", extractFaces(*mesh_, labels_));
    writePrompt(stem + ".prompt.json", shown_.effectiveBoxes(), shown_.clicks);
    message_ = "saved object.ply, object.labels.txt, object.prompt.json in " + out_;
    std::cout << message_ << "\n";
  }

  std::shared_ptr<pcl::PolygonMesh> mesh_;
  CutWorker worker_;
  SceneView view_;
  std::string out_;
  vtkNew<vtkRenderWindow> window_;
  vtkNew<vtkTextActor> status_, help_;
  vtkNew<BoxStyle> style_;
  EditState shown_;                    // the state whose labels are on screen
  std::optional<PendingCut> pending_;  // the cut the worker runs, if any
  bool save_when_done_ = false;
  bool full_help_ = false;
  std::vector<std::uint8_t> labels_;
  std::string message_;
  int poll_timer_ = -1;
  std::chrono::steady_clock::time_point last_status_render_;
};

int run(int argc, char** argv) {
  std::string scene_path = GRABCUT3D_DEMO_SCENE, prompt_path, view_path, screenshot_path,
              replay_path, record_path, hold_stage, out_dir = ".";
  int width = 1024, height = 768;
  bool exit_after = false;
  CaptureViewerOptions capture;
  po::options_description options(
      "usage: grabcut3d_viewer [SCENE] [--prompt PROMPT.json] [--out DIR]\n"
      "       grabcut3d_viewer SCENE --prompt PROMPT.json --screenshot OUT.png --exit\n"
      "       grabcut3d_viewer SCENE [--view VIEW.json] --replay EVENTS.log [--exit]\n"
      "       grabcut3d_viewer --capture CAPTURE [--rect u0,v0,u1,v1] [--paused] [--fps F] "
      "[--out DIR]\n\n"
      "Shows SCENE (.ply, .obj, .off, .stl, .vtk, .vtp; default: the bundled demo scene\n" +
      std::string(GRABCUT3D_DEMO_SCENE) +
      ").\nPress b and drag a rectangle around an object: it is segmented at once (3D GrabCut).\n"
      "Press h in the window for all keys.\n"
      "--capture shows a depth capture (an OpenNI2 recording .oni, or openni2:[URI] for a live\n"
      "device) frame by frame: drag a box on the image, and the object is segmented and followed\n"
      "through the next frames; s saves the frame's object as grabcut3d capture does.\n\noptions");
  options.add_options()("help,h", "show this help")(
      "scene", po::value(&scene_path), "scene mesh (also the first positional argument)")(
      "prompt", po::value(&prompt_path),
      "start with the boxes (and clicks) of this prompt, seen from box 1")(
      "view", po::value(&view_path), "start from the camera and image size of box 1 of this file")(
      "out", po::value(&out_dir)->default_value(out_dir), "folder the s key saves into")(
      "screenshot", po::value(&screenshot_path), "write the window as a PNG (after any replay)")(
      "replay", po::value(&replay_path), "play a vtkInteractorEventRecorder event log")(
      "record", po::value(&record_path), "record the session's events into this log")(
      "exit", po::bool_switch(&exit_after), "exit after the prompt, replay and screenshot")(
      "width", po::value(&width)->default_value(width), "window width (without prompt or view)")(
      "height", po::value(&height)->default_value(height), "window height")(
      "capture", po::value(&capture.input),
      "show this depth capture (.oni recording, openni2:[URI]) instead of a scene")(
      "rect", po::value(&capture.rect),
      "--capture: follow the object in this box u0,v0,u1,v1 (pixels) from the first frame")(
      "paused", po::bool_switch(&capture.paused), "--capture: start paused (space plays)")(
      "fps", po::value(&capture.fps)->default_value(capture.fps, "30"),
      "--capture: a recording's frames a second at most while playing (0: as fast as they are "
      "processed)");
  // For the tests of a box drawn while a cut runs: each cut pauses as this stage starts until a
  // new cut cancels it or something waits for it (a save, the end of a replay).
  po::options_description hidden;
  hidden.add_options()("hold-cut-at", po::value(&hold_stage), "tests: pause each cut at STAGE");
  po::positional_options_description positional;
  positional.add("scene", 1);
  const std::optional<po::variables_map> parsed =
      apps::parseArguments(options, argc, argv, positional, hidden);
  if (!parsed) return 0;
  const po::variables_map& values = *parsed;
  if (width < 64 || height < 64 || width > 8192 || height > 8192) {
    throw Error("--width and --height must lie in [64, 8192]");
  }
  if (!record_path.empty() && exit_after) throw Error("--record needs an interactive session");
  if (values.count("capture")) {
    if (values.count("scene") || !prompt_path.empty() || !view_path.empty() || !hold_stage.empty())
      throw Error(
          "--capture shows a capture: it takes no SCENE, --prompt, --view or --hold-cut-at");
    capture.out = out_dir;
    capture.replay = replay_path;
    capture.record = record_path;
    capture.screenshot = screenshot_path;
    capture.exit_after = exit_after;
    return runCaptureViewer(capture);
  }
  if (values.count("rect") || capture.paused || !values["fps"].defaulted())
    throw Error("--rect, --paused and --fps need --capture");

  // Everything is read and checked before the window opens.
  std::vector<BoxPrompt> boxes, view_boxes;
  std::vector<Click> clicks;
  if (!prompt_path.empty()) {
    PromptFile prompt = readPromptWithClicks(prompt_path);
    boxes = std::move(prompt.boxes);
    clicks = std::move(prompt.clicks);
  }
  if (!view_path.empty()) view_boxes = readPrompt(view_path);
  if (!replay_path.empty()) requireReadableFile(replay_path);
  if (scene_path == GRABCUT3D_DEMO_SCENE && !values.count("scene")) {
    std::cout << "no SCENE given: showing the bundled demo scene " << scene_path << "\n";
  }
  apps::Progress progress("grabcut3d_viewer", false);  // a line on stderr if reading is slow
  progress.start("reading " + scene_path);
  auto mesh = std::make_shared<pcl::PolygonMesh>(loadMesh(scene_path));
  progress.finish();
  try {
    faceCentroids(meshArraysFromPolygonMesh(*mesh));  // checks every face and vertex
  } catch (const Error& error) {
    throw Error(scene_path + ": " + error.what());
  }
  requireDisplay();

  Viewer viewer(mesh, out_dir);
  viewer.worker().holdAt(hold_stage);
  vtkRenderWindow* window = viewer.window();
  window->SetWindowName(("grabcut3d viewer: " + scene_path).c_str());
  // No multisampling: with Mesa's software OpenGL (Xvfb, no GPU) it halves the frame rate
  // (1M faces: 1.15 s a frame with 8 samples, 0.39 s without, on a busy 2-core machine).
  window->SetMultiSamples(0);
  if (exit_after && replay_path.empty()) window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  viewer.view().fitView();
  if (!boxes.empty()) {
    viewer.setPrompt(boxes, clicks);
    viewer.view().viewThrough(boxes.front().camera, window);
  }
  if (!view_boxes.empty()) viewer.view().viewThrough(view_boxes.front().camera, window);

  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  viewer.attach(interactor);
  interactor->Initialize();
  viewer.startPolling(interactor);
  viewer.render();

  if (!replay_path.empty()) {
    viewer.replay(interactor, replay_path);
    std::cout << "replayed " << replay_path << "\n";
  }
  if (!screenshot_path.empty()) {
    viewer.refresh();
    writeWindowPNG(window, screenshot_path);
    std::cout << "screenshot written to " << screenshot_path << "\n";
  }
  if (exit_after) return 0;

  if (record_path.empty()) {
    interactor->Start();
    return 0;
  }
  recordSession(interactor, record_path);
  std::cout << "events recorded to " << record_path << "\n";
  return 0;
}

}  // namespace
}  // namespace grabcut3d::viewer

int main(int argc, char** argv) {
  try {
    return grabcut3d::viewer::run(argc, argv);
  } catch (const grabcut3d::Error& error) {
    std::cerr << "grabcut3d_viewer: " << error.what() << "\n";
    return 2;
  } catch (const boost::program_options::error& error) {
    std::cerr << "grabcut3d_viewer: " << error.what() << " (see --help)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "grabcut3d_viewer: out of memory\n";
    return 3;
  }
}
