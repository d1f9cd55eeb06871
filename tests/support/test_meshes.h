#pragma once

// Small meshes with known topology and helpers on them, shared by the modules' tests.

#include <cmath>
#include <set>
#include <vector>

#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d::testing {

/// A regular tetrahedron, outward winding: 4 faces, 6 manifold edges.
inline MeshArrays tetrahedron() {
  MeshArrays mesh;
  mesh.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  mesh.addFace({0, 1, 2});
  mesh.addFace({0, 3, 1});
  mesh.addFace({0, 2, 3});
  mesh.addFace({1, 3, 2});
  return mesh;
}

/// A flat grid of nx x ny unit squares in the plane z = 0, each split into two triangles
/// (counter-clockwise seen from +z, normals +z).
inline MeshArrays grid(int nx, int ny) {
  MeshArrays mesh;
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x) mesh.points.emplace_back(float(x), float(y), 0.0f);
  auto id = [nx](int x, int y) { return y * (nx + 1) + x; };
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      mesh.addFace({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
      mesh.addFace({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
    }
  }
  return mesh;
}

/// `mesh` with `other` moved by `offset` after it, as one mesh (other's faces follow mesh's,
/// in their order).
inline MeshArrays withAppended(const MeshArrays& mesh, const MeshArrays& other,
                               const Eigen::Vector3f& offset) {
  MeshArrays both = mesh;
  const auto first = static_cast<std::int32_t>(both.points.size());
  for (const Eigen::Vector3f& p : other.points) both.points.push_back(p + offset);
  for (std::int64_t f = 0; f < other.numFaces(); ++f) {
    for (std::int64_t k = other.face_offsets[f]; k < other.face_offsets[f + 1]; ++k)
      both.face_vertices.push_back(first + other.face_vertices[k]);
    both.face_offsets.push_back(static_cast<std::int64_t>(both.face_vertices.size()));
  }
  return both;
}

/// `mesh` and a copy of it moved by `offset`, as one mesh (the copy's faces follow the
/// original's, same order).
inline MeshArrays withMovedCopy(const MeshArrays& mesh, const Eigen::Vector3f& offset) {
  return withAppended(mesh, mesh, offset);
}

/// Two triangles hinged on the edge (0,0,0)-(0,1,0), each leaning at `angle` radians from the
/// plane z = 0, normals on the +z side: a valley (concave) when angle > 0, a ridge (convex)
/// when angle < 0.
inline MeshArrays hinge(double angle) {
  MeshArrays mesh;
  const float c = static_cast<float>(std::cos(angle)), s = static_cast<float>(std::sin(angle));
  mesh.points = {{0, 0, 0}, {0, 1, 0}, {c, 0.5f, s}, {-c, 0.5f, s}};
  mesh.addFace({0, 2, 1});
  mesh.addFace({0, 1, 3});
  return mesh;
}

/// |a and b| / |a or b| of two masks of one size (1 when both are empty).
inline double maskIou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) both += a[i] && b[i], either += a[i] || b[i];
  return either ? double(both) / double(either) : 1.0;
}

/// The neighbours of `node` in `graph`.
inline std::set<std::int32_t> neighbourSet(const SurfaceGraph& graph, std::int32_t node) {
  return {graph.neighbors.begin() + graph.offsets[node],
          graph.neighbors.begin() + graph.offsets[node + 1]};
}

}  // namespace grabcut3d::testing
