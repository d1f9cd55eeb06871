#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "grabcut3d/algorithm/box_prompt.h"

namespace grabcut3d {

/// One frame of a depth camera as OpenNI records it: depth in millimetres (0: no return) and
/// an RGB888 colour image of the same size, both row-major.
struct DepthColourFrame {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth_mm;  ///< width * height
  std::vector<std::uint8_t> rgb;        ///< 3 * width * height, or empty (a depth-only camera)
};

/// Writes `frames` as an OpenNI2 recording (.oni, the format of openni::Recorder: a depth node
/// in ONI_PIXEL_FORMAT_DEPTH_1_MM and an image node in RGB888, both uncompressed, 30 fps,
/// seek tables included), so that OpenNI2's OniFile driver (and so pcl::io::OpenNI2Grabber and
/// playOpenNI2) plays it back. The fields of view are those of `camera`
/// (hfov = 2 atan(width / (2 fx))), from which the players derive their focal length. All
/// frames share one size, and all have colour (an image node is written) or none has. Atomic
/// (writeFileAtomically); throws grabcut3d::Error naming the path.
void writeOniRecording(const std::string& path, const std::vector<DepthColourFrame>& frames,
                       const PinholeCamera& camera);

/// Plays an .oni recording (`source` a file path) or a live OpenNI2 device (`source` empty:
/// the first device; or a device URI) and hands each organized XYZRGBA cloud, in the camera's
/// coordinates, to `each` with its frame number (from 0) and the camera it was back-projected
/// with (the depth focal length, from the stream's field of view; principal point at the image
/// centre), until the recording ends or `each` returns false.
/// - A recording is read with OpenNI2 in the OniFile driver's manual playback mode, once, with
///   no repeat: every depth frame in order, none dropped, as fast as `each` takes them, with the
///   colour frame nearest in time (black points where the recording has no colour at the
///   depth's size). The points of millimetre depth are those pcl::io::OpenNI2Grabber computes,
///   bit for bit (the grabber reads 100 um depth as millimetres too; here it is scaled), about
///   10x sooner on a 30-frame recording (grabcut3d_bench oni-playback). OpenNI2 shares one
///   player per file within a process: not while something else (a grabber, another call) has
///   the same recording open, or the frames start where that one's player is.
/// - A live device is played through pcl::io::OpenNI2Grabber: the frames as they come, those
///   that arrive while `each` works queued up to 16 deep.
/// Throws grabcut3d::Error naming the source when it cannot be opened ("no OpenNI2 device is
/// attached" for a live source without one) or a frame is malformed.
/// With `real_time`, frames come at the source's own rate and none waits: a recording's depth
/// frame is due at its timestamp after the first (OpenNI2 still reads it in manual mode, so
/// that no player thread runs: the races above), and a frame whose successor is due by the
/// time `each` is ready for it (one frame period later, at the stream's frame rate) is skipped,
/// as is a live device's frame when a newer one has come. `frame` is then the source's frame
/// number, with gaps where frames were skipped.
using OpenNI2FrameCallback =
    std::function<bool(std::size_t frame, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                       const PinholeCamera& camera)>;
struct OpenNI2Playback {
  bool real_time = false;
  std::size_t frames_delivered = 0;  ///< out: the source's frames (handed over or skipped)
  std::size_t frames_skipped = 0;    ///< out: of those, the ones not handed over
};
void playOpenNI2(const std::string& source, const OpenNI2FrameCallback& each,
                 OpenNI2Playback* playback = nullptr);

}  // namespace grabcut3d
