// grabcut3d_bench oni-playback: playOpenNI2 (OpenNI2's manual playback, each frame once)
// against pcl::io::OpenNI2Grabber (real-time playback in a loop) on the same recording.
#pragma once

#include <string>

namespace grabcut3d::bench {

/// Times, `repeat` times each (minimum reported), reading every depth frame of the recording at
/// `path` with playOpenNI2 and with pcl::io::OpenNI2Grabber (until it has delivered every frame
/// id once, whatever pass it comes on), and checks that both give the same points. Prints a
/// markdown table and writes it to out/oni_playback.md. Returns false if the points differ or
/// the grabber does not deliver every frame within a minute.
bool benchOniPlayback(const std::string& path, int repeat, const std::string& out);

}  // namespace grabcut3d::bench
