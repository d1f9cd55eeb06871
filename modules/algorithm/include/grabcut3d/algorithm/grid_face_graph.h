#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// The four triangles a pixel quad of an organized frame can give (pcl::OrganizedFastMesh's, in
/// its corner order). With i the quad's upper-left pixel, r = i + 1, d = i + width, dr = d + 1:
///   kRightCutUpper (i, dr, r)   kRightCutLower (i, d, dr)    split along i-dr
///   kLeftCutUpper  (i, d, r)    kLeftCutLower  (r, d, dr)    split along r-d
/// All four are wound the same way, so faces of such a grid never disagree in orientation.
enum class GridTriangle : std::uint8_t {
  kRightCutUpper = 0,
  kRightCutLower = 1,
  kLeftCutUpper = 2,
  kLeftCutLower = 3
};

/// Triangles of a pixel grid (a window of an organized frame), as flat arrays.
///   width, height   pixels of the grid; pixel (x, y) is index y * width + x
///   points          width * height positions (pixels no face uses may hold anything finite)
///   face_quad       per face: its quad's upper-left pixel y * width + x (x < width - 1,
///                   y < height - 1)
///   face_kind       per face: which triangle of its quad it is
/// A quad holds at most one triangle of each cut, and never triangles of both cuts that share
/// a quad side (OrganizedFastMesh's triangulations: one triangle, or the two of one cut).
struct GridMesh {
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::int32_t> face_quad;
  std::vector<GridTriangle> face_kind;

  std::int32_t numFaces() const { return static_cast<std::int32_t>(face_quad.size()); }
  void clearFaces() {
    face_quad.clear();
    face_kind.clear();
  }
  void addFace(std::int32_t quad, GridTriangle kind) {
    face_quad.push_back(quad);
    face_kind.push_back(kind);
  }
  /// The grid pixel of corner k (0, 1, 2) of face f, in the triangle's winding order.
  std::int32_t corner(std::int32_t f, int k) const;
};

/// The same mesh as MeshArrays (vertex v = grid pixel v), for buildFaceGraph and tests.
MeshArrays toMeshArrays(const GridMesh& grid);

/// Builds the face graph of a grid mesh by index arithmetic: the face across each side of a
/// triangle is found in the side tables of its quad and the neighbouring quads, with no
/// adjacency search. Node k is face k. The graph is buildFaceGraph(toMeshArrays(grid))'s, bit
/// for bit: the same centroids, normals and areas (polygon_geometry.h), the same links sorted by
/// neighbour, the same dΔ, and no normal reversed (the grid's faces agree in orientation). Its
/// scratch tables and the graph's arrays keep their capacity from one build to the next, so a
/// builder reused frame after frame touches no fresh memory once it has seen the largest grid.
/// Throws grabcut3d::Error for a face outside the grid or a quad side claimed twice.
class GridFaceGraphBuilder {
 public:
  void build(const GridMesh& grid, SurfaceGraph& graph);

 private:
  // Per quad: the face owning each of its four sides (-1: none), and its faces' count.
  std::vector<std::int32_t> side_owner_;
};

}  // namespace grabcut3d
