// grabcut3d capture: the object in a box, extracted from the organized frames of a depth-camera
// capture, frame by frame or followed through the recording.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "capture_frame.h"
#include "commands.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/cloud/cloud_io.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/object_follower.h"
#include "grabcut3d/cloud/oni_recording.h"
#include "grabcut3d/cloud/organized_frame.h"
#include "grabcut3d/io/mesh_io.h"
#include "parameter_options.h"

namespace grabcut3d::cli {

namespace po = boost::program_options;
namespace fs = std::filesystem;
using Frame = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {

/// The frames of CAPTURE: a folder of .pcd (sorted by name) or one .pcd file.
std::vector<std::string> captureFrames(const std::string& input) {
  if (fs::is_directory(input)) return listPCDFiles(input);
  requireReadableFile(input);
  std::string extension = fs::path(input).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension != ".pcd")
    throw Error(
        input + ": unknown capture format '" + extension +
        "'; expected an .oni recording, openni2:[URI], or organized .pcd frames (a file or a "
        "folder of them)");
  return {input};
}

struct FrameResult {
  nlohmann::json report;
};

/// One frame through the organized-frame path (organized_frame.h: the labels of the whole-frame
/// mesh and GrabCut3DMesh, from the box's pixels); `read_seconds` is the time the frame took to
/// arrive. The report gives the stages' seconds: read, mesh, graph, cut, write.
FrameResult processFrame(std::size_t index, const std::string& file, const Frame::Ptr& frame,
                         const PinholeCamera& camera, ObjectFollower& follower, bool lost_is_error,
                         const std::string& folder, double read_seconds) {
  Stopwatch watch;
  const FollowStep* found = nullptr;
  try {
    found = &follower.next(*frame, camera);
  } catch (const Error& error) {
    throw Error(file + ": " + error.what());
  }
  const FollowStep& step = *found;
  if (step.cut.segmentation.initial_foreground == 0 && lost_is_error)
    throw Error(file + ": no surface of the frame lies inside the box " +
                apps::rectText(step.box.rect));
  const double seconds = watch.lap();

  // The first frame is segmented before the output folder is made: a box that gives nothing
  // (or holds no valid pixel) writes nothing.
  if (lost_is_error) {
    std::error_code error;
    fs::create_directories(folder, error);
    if (!fs::is_directory(folder)) throw Error(folder + ": cannot create the output folder");
  }
  apps::writeFrameOutputs(folder, index, *frame, step);
  const double write_seconds = watch.lap();
  return {apps::frameReport(index, file, *frame, step, seconds, read_seconds, write_seconds)};
}

}  // namespace

int runCapture(const std::vector<std::string>& arguments) {
  std::string input, rect_text, folder;
  int frame_number = 0;
  bool all = false, real_time = false;
  Parameters parameters;
  po::options_description options(
      "usage: grabcut3d capture --input CAPTURE --rect u0,v0,u1,v1 [--frame N | --all] "
      "--output DIR\n\n"
      "Extracts the object in the box from the organized frames of a depth-camera capture.\n"
      "CAPTURE: an OpenNI2 recording (.oni, each frame once, in order), a live device through\n"
      "PCL's OpenNI2Grabber (openni2: for the first one attached, openni2:URI for one), an\n"
      "organized .pcd frame, or a folder of them (frames in name order). Frames are numbered\n"
      "from 0. The box is in the first processed frame's own pixels (u right, v down), seen\n"
      "by the recording's camera (OpenNI2: the depth focal length) or, for PCD frames, the\n"
      "Kinect-class default (fx = fy = 525 at 640 x 480). For each frame N:\n"
      "DIR/frame_N.object.ply (the object's faces), DIR/frame_N.object.pcd (its points),\n"
      "DIR/frame_N.labels.txt (one 0/1 line per pixel, row-major, 1 = object) and\n"
      "DIR/frame_N.png (the colour image, object in orange, box in cyan); DIR/report.json\n"
      "(per frame: counts and the seconds of each stage: read, mesh, graph, cut, write).\n"
      "Only the box's pixels and a margin are meshed (organized_frame.h): the labels are\n"
      "those of the whole frame's mesh.\n"
      "--all follows the object (object_follower.h): each frame's box is the previous object's\n"
      "pixels enlarged by 15% per side, and only points near the object as last seen are cut;\n"
      "a frame where nothing near it is found reports the object hidden (an empty object) and\n"
      "the next frames look for it where it was last seen.\n\noptions");
  options.add_options()("help,h", "show this help")(
      "input", po::value(&input)->required(), "capture: .oni, openni2:[URI], .pcd or a folder")(
      "rect", po::value(&rect_text)->required(), "the box u0,v0,u1,v1 in pixels")(
      "frame", po::value(&frame_number), "the frame to process (default 0)")(
      "all", po::bool_switch(&all), "every frame, following the object")(
      "real-time", po::bool_switch(&real_time),
      "play a recording at its own rate, skipping the frames that come while one is processed "
      "(a live device always is)")("output", po::value(&folder)->required(),
                                   "output folder (created if missing)");
  FollowParameters follow_parameters;
  po::options_description follow_options("following (--all; object_follower.h)");
  follow_options.add_options()(
      "follow-box-margin", po::value(&follow_parameters.box_margin)->default_value(0.15, "0.15"),
      "the next box: the object's pixels enlarged by this share of its size per side")(
      "follow-gate", po::value(&follow_parameters.gate_margin)->default_value(1.0, "1"),
      "points beyond (1 + this) times the object's radius from its centre are left out")(
      "follow-min-kept", po::value(&follow_parameters.min_kept)->default_value(0.5, "0.5"),
      "a cut is the object when this share of its points lie near its last points")(
      "follow-reach", po::value(&follow_parameters.reach)->default_value(0.25, "0.25"),
      "near: within this many object radii (voxels of that size)")(
      "follow-seeds", po::value(&follow_parameters.seed_reach)->default_value(0.0, "0"),
      "points within this many object radii of its last inner points are object seeds; 0: none")(
      "follow-seed-core", po::value(&follow_parameters.seed_core)->default_value(0.6, "0.6"),
      "seeds only from points within this many object radii of its centre")(
      "follow-whole-view", po::value(&follow_parameters.whole_view)->default_value(0.0, "0"),
      "after a view smaller than this share of the largest, the box covers the last whole view "
      "(0.9 pays on the learn recordings, not the test ones); 0: off")(
      "follow-refuse-fallback",
      po::value(&follow_parameters.refuse_fallback)->default_value(false, "false"),
      "a cut the solver answered with the box's region (its fallback) is not the object");
  options.add(follow_options);
  // A capture has no clicks: every parameter but theirs.
  po::options_description parameter_options("parameters (docs/parameters.md)");
  apps::addParameterOptions(parameter_options, parameters, apps::ParameterDefaults::kShown,
                            apps::notInGroup("clicks"));
  options.add(parameter_options);
  if (!parseArguments(options, arguments)) return 0;
  validateParameters(parameters);
  const bool frame_given = std::find_if(arguments.begin(), arguments.end(), [](const auto& a) {
                             return a == "--frame" || a.rfind("--frame=", 0) == 0;
                           }) != arguments.end();
  if (all && frame_given) throw Error("--frame and --all exclude each other");
  PixelRect rect = apps::parseRect(rect_text);

  // Everything about the first frame is read and checked before anything is written.
  nlohmann::json report = apps::captureReport(input, rect, all);
  std::cout << std::fixed << std::setprecision(3);
  std::size_t processed = 0;
  // One follower for the whole capture: the object as last seen is the next frame's evidence,
  // and the segmenter's buffers are reused from frame to frame.
  ObjectFollower follower(rect, parameters, follow_parameters);
  // One frame: the first one's box is checked, and the frame segmented, before the output
  // folder is created, so a bad box writes nothing; later ones follow the object.
  auto process = [&](std::size_t index, const std::string& name, const Frame::Ptr& frame,
                     const PinholeCamera& camera, double read_seconds) {
    if (processed == 0) apps::frameBox(name, camera, rect);
    FrameResult result;
    try {
      result =
          processFrame(index, name, frame, camera, follower, processed == 0, folder, read_seconds);
    } catch (const Error& error) {
      // After the first frame, what was written stays whole and the report says where the
      // capture stopped (a frame of another size, an unreadable frame).
      if (processed > 0) {
        report["stopped"] = {{"frame", index}, {"reason", error.what()}};
        writeTextFileAtomically(folder + "/report.json", report.dump(2) + "\n");
      }
      throw;
    }
    ++processed;
    const auto& box = result.report["rect"];
    std::cout << "frame " << index << " (" << name << "): object "
              << result.report["object_points"].get<std::int64_t>() << " points, "
              << result.report["seconds"].get<double>() << " s, box "
              << apps::rectText({box[0], box[1], box[2], box[3]});
    if (result.report["hidden"].get<bool>())
      std::cout << " (hidden: " << result.report["hidden_reason"].get<std::string>()
                << "; the box stays)";
    std::cout << "\n";
    report["frames"].push_back(result.report);
    writeTextFileAtomically(folder + "/report.json", report.dump(2) + "\n");
  };

  if (const auto source = apps::openNI2Source(input)) {
    // A recording or a live device, frame by frame as OpenNI2 delivers them. A frame's read
    // time: from the end of the previous frame's work (or the start) to its copy here.
    Stopwatch since_last, since_first;
    OpenNI2Playback playback;
    const bool live = input.rfind("openni2:", 0) == 0;
    playback.real_time = real_time || live;
    playOpenNI2(
        *source,
        [&](std::size_t index, const Frame& cloud, const PinholeCamera& camera) {
          if (!all && index < std::size_t(frame_number)) return true;
          auto frame = std::make_shared<Frame>(cloud);
          const double read_seconds = since_last.lap();
          if (processed == 0) since_first.lap();
          process(index, input + " frame " + std::to_string(index), frame, camera, read_seconds);
          since_last.lap();
          return all;
        },
        &playback);
    const double seconds = since_first.elapsed();
    report["playback"] = {{"real_time", playback.real_time},
                          {"frames_delivered", playback.frames_delivered},
                          {"frames_processed", processed},
                          {"frames_skipped", playback.frames_skipped},
                          {"seconds", seconds},
                          {"frames_per_second", seconds > 0 ? processed / seconds : 0.0}};
    if (processed > 0) writeTextFileAtomically(folder + "/report.json", report.dump(2) + "\n");
    if (playback.real_time && processed > 0)
      std::cout << processed << " of " << playback.frames_delivered << " frames processed ("
                << playback.frames_skipped << " skipped), "
                << report["playback"]["frames_per_second"].get<double>() << " frames a second\n";
    if (processed == 0)
      throw Error("--frame " + std::to_string(frame_number) + ": " + input +
                  " has fewer frames (numbered from 0)");
  } else {
    const std::vector<std::string> files = captureFrames(input);
    if (frame_number < 0 || std::size_t(frame_number) >= files.size())
      throw Error("--frame " + std::to_string(frame_number) + ": " + input + " has " +
                  std::to_string(files.size()) + " frame(s), numbered from 0");
    const std::size_t begin = all ? 0 : std::size_t(frame_number);
    const std::size_t end = all ? files.size() : begin + 1;
    for (std::size_t index = begin; index < end; ++index) {
      Stopwatch read;
      auto frame = std::make_shared<Frame>(loadOrganizedPCD(files[index]));
      const double read_seconds = read.lap();
      // PCD frames carry no calibration: the Kinect-class default.
      process(index, files[index], frame, kinectCamera(int(frame->width), int(frame->height)),
              read_seconds);
    }
  }
  std::cout << "outputs written to " << folder << "\n";
  if (input.rfind("openni2:", 0) == 0) {
    // Every output is written. A live device's grabber is stopped but never destroyed
    // (playOpenNI2): leave without OpenNI2's teardown at exit. A recording's player is closed
    // before this, and the exit is an ordinary one (160 runs here, none crashed).
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(0);
  }
  return 0;
}

}  // namespace grabcut3d::cli
