#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/node_mask.h"

namespace grabcut3d {

/// What the user gave, on a SurfaceGraph: the one input of GrabCutSolver::segment.
///   boxes               the rectangles and their cameras; F = the nodes inside every frustum
///   clicks              corrective clicks resolved to nodes (pickFace in the mesh module)
///   initial_foreground  F given directly (one flag per node) instead of the boxes' frusta;
///                       the boxes, if any, still serve the stages that look through their
///                       cameras (the box-edge prior, the hidden-part weight), which run only
///                       when boxes are given
struct Prompt {
  std::vector<BoxPrompt> boxes;
  std::vector<ClickSeed> clicks;
  std::optional<NodeMask> initial_foreground;

  /// F from the boxes' frusta.
  static Prompt ofBoxes(std::vector<BoxPrompt> boxes, std::vector<ClickSeed> clicks = {}) {
    return Prompt{std::move(boxes), std::move(clicks), std::nullopt};
  }
  /// F given, with the boxes (if any) that made it.
  static Prompt ofForeground(NodeMask foreground, std::vector<BoxPrompt> boxes = {},
                             std::vector<ClickSeed> clicks = {}) {
    return Prompt{std::move(boxes), std::move(clicks), std::move(foreground)};
  }
};

}  // namespace grabcut3d
