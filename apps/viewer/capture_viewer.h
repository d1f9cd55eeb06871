#pragma once

#include <optional>
#include <string>

namespace grabcut3d::viewer {

/// grabcut3d_viewer --capture: what the command line asked for.
///   input       an .oni recording or openni2:[URI]
///   rect        the box of the first frame (u0,v0,u1,v1), empty: none
///   out         the folder s saves into (made when s first saves)
///   fps         a recording's frames a second at most while playing (0: as fast as they are
///               processed); a live device comes at its own rate
///   paused      start paused (space plays, n steps)
///   replay, record, screenshot, exit_after: as for a scene
struct CaptureViewerOptions {
  std::string input, rect, out = ".", replay, record, screenshot;
  double fps = 30.0;
  bool paused = false;
  bool exit_after = false;
};

/// Runs the capture view; throws Error for bad input before the window opens (nothing is
/// written then). Returns the exit status.
int runCaptureViewer(const CaptureViewerOptions& options);

}  // namespace grabcut3d::viewer
