#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/surface_graph.h"
#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d {

/// The simulated user of the corrective-click protocol (docs/evaluation.md, "Corrective
/// clicks"), as in the interactive segmentation papers: after each result, one click at the
/// centre of the largest wrongly labelled region.

/// The centre of the largest error region: `node` -1 when no node is wrong.
///   regions   connected parts (over the graph's links) of the false positives (label 1,
///             truth 0) and, separately, of the false negatives; the largest by node count,
///             ties to the region holding the smallest node
///   centre    the node of that region farthest in link hops from its boundary (its nodes with
///             a link leaving the region, or with fewer than 3 links: a face with an open
///             edge); ties to the smallest node; a region without boundary gives its smallest
///   object    true for a false-negative region (the user marks the object there)
struct SimulatedClick {
  std::int32_t node = -1;
  bool object = true;
  std::int64_t region_nodes = 0;
};
SimulatedClick largestErrorCentre(const SurfaceGraph& graph,
                                  const std::vector<std::uint8_t>& labels,
                                  const std::vector<std::uint8_t>& truth);

/// How the user's click on `node` is made from `camera`: the pixel its position (the face
/// centroid) projects to, when that pixel lies in the image and its ray hits that very face of
/// `view` first (pickFace); otherwise (behind the camera, outside the image, hidden behind a
/// nearer face) nothing: the protocol then gives the face itself as the constraint.
std::optional<Click> clickOnNode(const MeshView& view, const SurfaceGraph& graph,
                                 const PinholeCamera& camera, std::int32_t node, bool object);

}  // namespace grabcut3d
