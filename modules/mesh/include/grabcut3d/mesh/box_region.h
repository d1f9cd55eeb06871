#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d {

/// The initial foreground F of a prompt, read from the mesh in place: the faces whose centroid
/// lies inside every box's frustum, in increasing order. The same faces as
/// insideAllFrusta(faceCentroids(mesh), boxes), without computing every face's centroid: a
/// frustum is convex and a centroid lies in the convex hull of its face's corners, so a face
/// whose corners all lie outside one plane of a frustum (by a margin far above rounding) is
/// outside it; only the other faces get their centroid and the exact test.
///
/// `scan` is scanVertices(view). Checks the mesh on the way, with the errors faceCentroids
/// gives (the first face of fewer than 3 corners or naming a vertex out of range, else the
/// first non-finite vertex, used or not), and the boxes as insideAllFrusta does.
std::vector<std::int32_t> facesInsideAllFrusta(const MeshView& view, const VertexScan& scan,
                                               const std::vector<BoxPrompt>& boxes);

/// The faces a segmentation of F can involve, as a mesh of their own.
///   faces        r   F and every face sharing an edge with it, increasing (faceRegion's list)
///   foreground   r   1 where faces[k] is in F
///   mesh             face k is the view's face faces[k]; its vertices renumbered in the order
///                    the faces first use them, so buildFaceGraph(mesh) gives the graph
///                    buildFaceGraph(whole mesh, faces) gives, link for link
struct BoxRegion {
  std::vector<std::int32_t> faces;
  std::vector<std::uint8_t> foreground;
  MeshArrays mesh;
};

/// The region of `foreground_faces` (increasing face indices, e.g. facesInsideAllFrusta's).
/// Throws Error for a corner index outside the vertices.
BoxRegion boxRegion(const MeshView& view, const std::vector<std::int32_t>& foreground_faces);

/// Both steps, sharing one per-vertex scratch array (memory first touched costs time); with
/// `timings`, appends the stages "frustum" and "region".
BoxRegion findBoxRegion(const MeshView& view, const VertexScan& scan,
                        const std::vector<BoxPrompt>& boxes, StageTimings* timings = nullptr);

}  // namespace grabcut3d
