#pragma once

// What grabcut3d capture and grabcut3d_viewer --capture share about a depth capture's frames:
// the box flag, the source of a CAPTURE argument, the overlay picture of a frame, and the files
// and report a followed frame is saved as.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <nlohmann/json.hpp>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/cloud/object_follower.h"
#include "rgb_image.h"

namespace grabcut3d::apps {

using CaptureFrame = pcl::PointCloud<pcl::PointXYZRGBA>;

/// "u0,v0,u1,v1" (pixels) as a rectangle; throws Error naming `flag` and the text otherwise.
PixelRect parseRect(const std::string& text, const std::string& flag = "--rect");
/// "[u0, v0, u1, v1]" with one decimal.
std::string rectText(const PixelRect& rect);

/// The box of `rect` in the frame's own pixels, seen by the frame's `camera`: wholly outside
/// the image is an error naming `name` and the rectangle, partly outside is clipped to it.
BoxPrompt frameBox(const std::string& name, const PinholeCamera& camera, const PixelRect& rect);

/// The OpenNI2 source of CAPTURE: an .oni recording (its path) or "openni2:[URI]" (a live
/// device: the first one, or the one of URI, as playOpenNI2 takes it); none for other inputs.
std::optional<std::string> openNI2Source(const std::string& input);

/// The object's faces as a mesh of their own, with every field of the frame's points: what
/// extractFaces gives of the whole frame's organizedPolygonMesh (vertices numbered in the order
/// the faces first use them).
pcl::PolygonMesh objectMesh(const CaptureFrame& frame, const std::vector<std::int32_t>& triangles);

/// The colour image of an organized frame (shaded by depth when it has no colour), the object's
/// pixels (`object`, one entry per pixel, or empty: no object) blended with the viewer's object
/// orange, pixels without depth dark, the box (if any) outlined in the viewer's box-1 colour
/// (two pixels wide, clipped to the image). Throws Error when `object` is neither empty nor one
/// entry per pixel.
RgbImage frameOverlay(const CaptureFrame& frame, const std::vector<std::uint8_t>& object,
                      const std::optional<PixelRect>& box);

/// frameOverlay written as a PNG (width x height, atomically). Throws Error naming the path when
/// it cannot be written.
void writeFrameImage(const std::string& path, const CaptureFrame& frame,
                     const std::vector<std::uint8_t>& object, const PixelRect& box);

/// Writes a followed frame's outputs into `folder` (which must exist), as `grabcut3d capture`
/// does for frame `index`: frame_N.object.ply (the object's faces), frame_N.object.pcd (its
/// points), frame_N.labels.txt (one 0/1 line per pixel, row-major) and frame_N.png
/// (writeFrameImage with the step's box). Each file is written atomically.
void writeFrameOutputs(const std::string& folder, std::size_t index, const CaptureFrame& frame,
                       const FollowStep& step);

/// The report of one followed frame (an entry of capture's report.json "frames"): its number,
/// `name`, size, box, counts, whether the object is hidden, and `seconds` (the follower's) with
/// the stage timings (read: `read_seconds`, mesh, graph, cut, mask; write: `write_seconds`).
nlohmann::json frameReport(std::size_t index, const std::string& name, const CaptureFrame& frame,
                           const FollowStep& step, double seconds, double read_seconds,
                           double write_seconds);

/// capture's report.json with no frame yet: the input, the user's box, whether the object is
/// followed, and an empty "frames" array for frameReport's entries.
nlohmann::json captureReport(const std::string& input, const PixelRect& rect, bool follow);

}  // namespace grabcut3d::apps
