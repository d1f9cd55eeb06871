// grabcut3d_bench frames: per object on the OSD Kinect frames, a frame and its box to a pixel
// mask by the organized-frame path, by today's whole-frame path and by PCL's LCCP on the crop.
#pragma once

#include <string>

namespace grabcut3d::bench {

/// Times the three paths on every ground-truth object of the OSD frames in `folder` (the
/// first `max_frames` in name order when > 0), `repeat` runs each, interleaved; prints a
/// markdown table and writes it to out/frames.md. Returns false if the organized-frame path's
/// labels differ from today's path on any object.
bool benchFrames(const std::string& folder, int repeat, int max_frames, const std::string& out);

}  // namespace grabcut3d::bench
