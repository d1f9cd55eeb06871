#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// A polygon mesh as flat arrays, the form every mesh source (pcl::PolygonMesh, vtkPolyData,
/// our readers) is turned into before the face graph is built.
///   points         v   vertex positions
///   face_offsets   f+1 face k's vertices are face_vertices[face_offsets[k] .. face_offsets[k+1])
///   face_vertices      vertex indices, polygons of any size >= 3, in their winding order
struct MeshArrays {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::int64_t> face_offsets{0};
  std::vector<std::int32_t> face_vertices;

  std::int32_t numFaces() const { return static_cast<std::int32_t>(face_offsets.size() - 1); }
  std::int32_t numPoints() const { return static_cast<std::int32_t>(points.size()); }
  void addFace(std::initializer_list<std::int32_t> vertices);
};

/// What the face graph builder found in the mesh's topology.
struct MeshTopologyReport {
  std::int64_t manifold_edges = 0;         ///< edges shared by exactly two faces
  std::int64_t boundary_edges = 0;         ///< edges of one face only: no link
  std::int64_t nonmanifold_edges = 0;      ///< edges of three or more faces: all pairs linked
  std::int64_t degenerate_faces = 0;       ///< zero area: normal left as the zero vector
  std::int64_t flipped_faces = 0;          ///< normals reversed to agree with their neighbours
  std::int64_t orientation_conflicts = 0;  ///< manifold edges left inconsistent (non-orientable)
  std::int32_t components = 0;             ///< connected components of the face graph
};

/// Builds the face-adjacency (dual) graph: node k is face k, two faces are linked when they
/// share an edge (same two vertex indices, either direction). Centroids are area-weighted over
/// a fan triangulation, normals and areas come from Newell's formula, so n-gons are faces like
/// triangles. Boundary edges give no link; a non-manifold edge links every pair of its faces.
///
/// Orientation: the convexity test needs normals that agree across edges, so the builder walks
/// each component across manifold edges and reverses the normals of faces wound against their
/// neighbours; per component, the orientation carrying the larger area wins. The mesh itself is
/// not changed. Non-manifold edges do not propagate orientation.
///
/// Throws grabcut3d::Error naming the face for fewer than 3 vertices or an index out of range,
/// and naming the vertex for a non-finite coordinate. Faces with a repeated vertex are kept; the
/// repeated corner contributes no edge.
///
/// `cancel` is checked between the builder's passes (each linear in the faces): a set token
/// makes it throw Cancelled, and `report` is then left as it was.
SurfaceGraph buildFaceGraph(const MeshArrays& mesh, MeshTopologyReport* report = nullptr,
                            const CancelToken& cancel = CancelToken());

/// The face graph of a subset of the faces: node k is face faces[k] (listed in increasing
/// order), linked to the other listed faces it shares an edge with. The same rules as above,
/// applied within the subset (orientation is decided per connected part of the subset).
SurfaceGraph buildFaceGraph(const MeshArrays& mesh, const std::vector<std::int32_t>& faces,
                            MeshTopologyReport* report = nullptr,
                            const CancelToken& cancel = CancelToken());

/// The centroid of every face, as buildFaceGraph computes them (for the frustum test before any
/// graph exists); faceCentroid: one face, unchecked.
std::vector<Eigen::Vector3d> faceCentroids(const MeshArrays& mesh);
Eigen::Vector3d faceCentroid(const MeshArrays& mesh, std::int32_t face);

/// The faces of `core` (one entry per face) and every face sharing an edge with one of them, in
/// increasing order: the only faces a segmentation of `core` can involve. A few faces that share
/// only two vertices with the core but no edge may be included too.
std::vector<std::int32_t> faceRegion(const MeshArrays& mesh, const std::vector<std::uint8_t>& core);

}  // namespace grabcut3d
