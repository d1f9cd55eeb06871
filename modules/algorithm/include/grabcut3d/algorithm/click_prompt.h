#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// A corrective click after the box: a pixel of a camera (the same pinhole model as the boxes')
/// on the object (object = true) or on the background. The face hit first by the ray through the
/// pixel, and the faces within a small geodesic disc around it, become hard constraints:
/// label 1 for an object click, label 0 for a background click.
struct Click {
  PinholeCamera camera;
  Eigen::Vector2d pixel{0.0, 0.0};
  bool object = true;
};

/// Throws grabcut3d::Error naming the click (by index) and the field that is invalid: the camera
/// (as validateBoxPrompt checks it) or a pixel that is not finite or lies outside the image
/// [0, width] x [0, height].
void validateClick(const Click& click, std::size_t index = 0);

/// A click resolved to a node of a SurfaceGraph (a face of a mesh's face graph).
struct ClickSeed {
  std::int32_t node = 0;
  bool object = true;
};

/// Label constraints per node, from clicks: -1 free, 0 forced background, 1 forced object.
/// Each seed's geodesic disc of `radius` (over the `crossable` links) takes the seed's label, in
/// order (a later click's disc overrides an earlier one's); then every clicked node itself takes
/// its click's label (the later of two clicks on one node wins), so a clicked node always has its
/// own label. Throws Error naming the seed when its node is out of range.
std::vector<std::int8_t> clickConstraints(const SurfaceGraph& graph,
                                          const std::vector<ClickSeed>& seeds, double radius,
                                          const std::vector<std::uint8_t>& crossable = {});

}  // namespace grabcut3d
