#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d {

/// The face of `view` the ray through the click's pixel hits first (the nearest hit in front
/// of the camera, not any hit; polygons are fan-triangulated, both sides count), -1 when the
/// ray hits none. Ties in distance go to the smaller face index. Corners out of range are
/// skipped here (the graph builder reports them).
std::int64_t pickFace(const MeshView& view, const Click& click);

/// The faces of `view` whose centroid lies within `radius` of `point` (increasing indices):
/// every face of a geodesic disc of that radius around a face at `point` is among them, since a
/// link's geodesic is never shorter than the distance between the centroids it joins.
std::vector<std::int32_t> facesNear(const MeshView& view, const Eigen::Vector3d& point,
                                    double radius);

}  // namespace grabcut3d
