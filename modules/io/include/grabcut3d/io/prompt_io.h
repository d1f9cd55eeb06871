#pragma once

#include <string>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/click_prompt.h"

namespace grabcut3d {

/// The prompt file format:
///   {"boxes": [{"camera": {"width": 640, "height": 480, "fx": 525.0, "fy": 525.0,
///                          "cx": 319.5, "cy": 239.5,
///                          "world_to_camera": [[r00, r01, r02, t0], [r10, r11, r12, t1],
///                                              [r20, r21, r22, t2], [0, 0, 0, 1]]},
///               "rect": [u_min, v_min, u_max, v_max],
///               "depth": [near, far]}],          ("depth" optional; any number of boxes)
///    "clicks": [{"camera": {...}, "pixel": [u, v], "object": true}]}
/// "clicks" is optional: corrective clicks after the boxes (click_prompt.h), in order, each with
/// a camera in the boxes' format, a pixel and whether it marks the object (true) or the
/// background (false).
/// Parses prompt JSON. `source` names the text in messages (a file name). Throws Error
/// naming the source and the JSON path of the problem (e.g. "boxes[1].camera.fx: expected a
/// number", "clicks[2].pixel: expected an array of 2 numbers"). Every box is validated with
/// validateBoxPrompt, every click with validateClick.
/// What a prompt file holds: clicks as pixels of a camera (the solver's Prompt, algorithm/prompt.h,
/// has them resolved to nodes: GrabCut3DMesh::setClicks does that).
struct PromptFile {
  std::vector<BoxPrompt> boxes;
  std::vector<Click> clicks;
};
PromptFile parsePromptWithClicks(const std::string& text, const std::string& source);
PromptFile readPromptWithClicks(const std::string& path);
/// The boxes alone (the clicks are checked all the same).
std::vector<BoxPrompt> parsePrompt(const std::string& text, const std::string& source);
std::vector<BoxPrompt> readPrompt(const std::string& path);

/// The JSON text of the boxes and clicks, in the format above (round-trips through
/// parsePromptWithClicks; no "clicks" member when there is none).
std::string promptToJson(const std::vector<BoxPrompt>& boxes,
                         const std::vector<Click>& clicks = {});
/// Writes the prompt file atomically.
void writePrompt(const std::string& path, const std::vector<BoxPrompt>& boxes,
                 const std::vector<Click>& clicks = {});

}  // namespace grabcut3d
