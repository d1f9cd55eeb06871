#pragma once

// Lengths and discs measured along the surface: over the links' geodesic lengths
// (SurfaceGraph::geodesic, centroid -> shared-edge midpoint -> centroid).

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// The median length (geodesic) of the links with an end in `nodes` (one flag per node; empty:
/// all links), 0 when there is none: the sampling distance of the surface, the unit of
/// Parameters::ComponentFilter::hole_bridge_links. The solver passes F, whose links are the same in the box
/// region's graph and in the whole mesh's.
double medianLinkLength(const SurfaceGraph& graph, const std::vector<std::uint8_t>& nodes = {});

/// The nodes within geodesic distance `radius` of `centre` (shortest paths over the links'
/// geodesic lengths), increasing; the centre always. With `crossable` (one flag per directed
/// link, e.g. "not a crease"), paths use only the links flagged 1.
std::vector<std::int32_t> geodesicDisc(const SurfaceGraph& graph, std::int32_t centre,
                                       double radius,
                                       const std::vector<std::uint8_t>& crossable = {});

}  // namespace grabcut3d
