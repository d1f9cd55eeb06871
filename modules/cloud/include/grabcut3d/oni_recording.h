#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "grabcut3d/box_prompt.h"

namespace grabcut3d {

/// One frame of a depth camera as OpenNI records it: depth in millimetres (0: no return) and
/// an RGB888 colour image of the same size, both row-major.
struct DepthColourFrame {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth_mm;  ///< width * height
  std::vector<std::uint8_t> rgb;        ///< 3 * width * height
};

/// Writes `frames` as an OpenNI2 recording (.oni, the format of openni::Recorder: a depth node
/// in ONI_PIXEL_FORMAT_DEPTH_1_MM and an image node in RGB888, both uncompressed, 30 fps,
/// seek tables included), so that OpenNI2's OniFile driver, and through it
/// pcl::io::OpenNI2Grabber, plays it back. The fields of view are those of `camera`
/// (hfov = 2 atan(width / (2 fx))), from which the grabber derives its focal length. All
/// frames share one size. Atomic (writeFileAtomically); throws grabcut3d::Error naming the path.
void writeOniRecording(const std::string& path, const std::vector<DepthColourFrame>& frames,
                       const PinholeCamera& camera);

/// Plays an .oni recording (`source` a file path) or a live OpenNI2 device (`source` empty:
/// the first device; or a device URI) through pcl::io::OpenNI2Grabber and hands each organized
/// XYZRGBA cloud, in the camera's coordinates, to `each` with its frame number (from 0) and the
/// camera PCL back-projected it with (the device's depth focal length, from its field of view;
/// principal point at the image centre), until the recording ends or `each` returns false.
/// Frames are handed out in order and none is dropped (recordings loop in the driver, so a frame
/// missed on one pass is taken on the next). Throws grabcut3d::Error naming the source when it
/// cannot be opened ("no OpenNI2 device is attached" for a live source without one).
using OpenNI2FrameCallback =
    std::function<bool(std::size_t frame, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                       const PinholeCamera& camera)>;
void playOpenNI2(const std::string& source, const OpenNI2FrameCallback& each);

}  // namespace grabcut3d
