#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d {

/// Per-vertex object mask from a per-face one: a vertex is object when at least half of the
/// faces that use it are object (majority, ties to the object). A vertex no face uses is 0.
std::vector<std::uint8_t> vertexMaskFromFaces(const MeshArrays& mesh,
                                              const std::vector<std::uint8_t>& face_mask);

/// Per-face object mask from a per-vertex one: a face is object when more than half of its
/// vertices are object (2 or 3 of a triangle's).
std::vector<std::uint8_t> faceMaskFromVertices(const MeshArrays& mesh,
                                               const std::vector<std::uint8_t>& vertex_mask);

/// Per-face segment labels from per-face part claims: `claims[p]` is part p's face mask. A face
/// claimed by one part gets its id p; a face claimed by several parts goes to the one whose
/// claim is smallest (fewest faces; ties to the lower id), the more specific extraction; a face
/// claimed by none gets the label `unclaimed` (grabcut3d_eval passes the number of parts: the
/// unclaimed faces form one extra segment).
std::vector<std::int32_t> assembleParts(const std::vector<std::vector<std::uint8_t>>& claims,
                                        std::size_t faces, std::int32_t unclaimed);

}  // namespace grabcut3d
