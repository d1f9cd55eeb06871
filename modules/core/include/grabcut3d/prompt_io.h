#pragma once

#include <string>
#include <vector>

#include "grabcut3d/box_prompt.h"

namespace grabcut3d {

/// The prompt file format:
///   {"boxes": [{"camera": {"width": 640, "height": 480, "fx": 525.0, "fy": 525.0,
///                          "cx": 319.5, "cy": 239.5,
///                          "world_to_camera": [[r00, r01, r02, t0], [r10, r11, r12, t1],
///                                              [r20, r21, r22, t2], [0, 0, 0, 1]]},
///               "rect": [u_min, v_min, u_max, v_max],
///               "depth": [near, far]}]}          ("depth" optional; any number of boxes)
/// Parses prompt JSON. `source` names the text in messages (a file name). Throws Error
/// naming the source and the JSON path of the problem (e.g. "boxes[1].camera.fx: expected a
/// number"). Every box is validated with validateBoxPrompt.
std::vector<BoxPrompt> parsePrompt(const std::string& text, const std::string& source);
std::vector<BoxPrompt> readPrompt(const std::string& path);

/// The JSON text of the boxes, in the format above (round-trips through parsePrompt).
std::string promptToJson(const std::vector<BoxPrompt>& boxes);
/// Writes the prompt file atomically.
void writePrompt(const std::string& path, const std::vector<BoxPrompt>& boxes);

}  // namespace grabcut3d
