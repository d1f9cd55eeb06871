#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <pcl/PolygonMesh.h>
#include <Eigen/Core>

#include "grabcut3d/algorithm/mesh_graph.h"

class vtkPolyData;

namespace grabcut3d {

/// A polygon mesh read in place: pointers into its owner's storage (a vtkPolyData's point and
/// cell arrays, a pcl::PolygonMesh's cloud and polygons, a MeshArrays), so that a box region
/// can be found without copying the scene. The owner must outlive the view and stay unchanged.
///
/// Vertices: num_points records of `point_stride` bytes from `point_data`; coordinate a of
/// vertex v is the float or double at point_data + v * point_stride + axis_offsets[a]. Like
/// MeshArrays, consumers use the coordinates rounded to float.
/// Faces, one of two layouts:
///   Csr           face f's corners are indices[offsets[f] .. offsets[f+1]), offsets and
///                 indices 32- or 64-bit integers (VTK's cell arrays, MeshArrays)
///   PolygonList   face f's corners are polygons[f].vertices (PCL)
struct MeshView {
  enum class Scalar { Float32, Float64 };
  enum class Integer { Int32, Int64 };
  enum class FaceLayout { Csr, PolygonList };

  std::int32_t num_points = 0;
  const std::uint8_t* point_data = nullptr;
  std::size_t point_stride = 0;
  std::array<std::size_t, 3> axis_offsets{0, 0, 0};
  Scalar point_type = Scalar::Float32;

  std::int64_t num_faces = 0;
  FaceLayout face_layout = FaceLayout::Csr;
  const void* offsets = nullptr;
  Integer offset_type = Integer::Int64;
  const void* indices = nullptr;
  Integer index_type = Integer::Int32;
  const pcl::Vertices* polygons = nullptr;

  /// Float copies of points the source stores in another type (VTK's integer points, PCL
  /// fields of mixed types); point_data points into it then.
  std::shared_ptr<const std::vector<Eigen::Vector3f>> converted_points;
};

/// The view of VTK polydata: its points (float and double arrays in place, other types
/// converted) and its Polys cell array in place (vertices, lines and strips are not faces).
/// Throws Error for a null pointer.
MeshView viewOfPolyData(vtkPolyData* polydata);

/// The view of a PCL mesh: its cloud's x, y, z fields and its polygons, in place. Throws Error
/// when the cloud has no float or double x, y, z fields or its data is shorter than its points.
MeshView viewOfPolygonMesh(const pcl::PolygonMesh& mesh);

/// The view of our own flat arrays.
MeshView viewOfMeshArrays(const MeshArrays& mesh);

/// The viewed mesh copied into flat arrays (points rounded to float). Throws Error naming the
/// face when a corner index lies outside the vertices.
MeshArrays toMeshArrays(const MeshView& view);

/// The centroid of one face of the view, the number buildFaceGraph gives it as a node position.
/// Throws Error for a face out of range, of fewer than 3 corners or with a corner out of range.
Eigen::Vector3d faceCentroid(const MeshView& view, std::int64_t face);

/// What a pass over every vertex finds: the largest coordinate magnitude, and the first vertex
/// with a non-finite coordinate after rounding to float (-1 if none).
struct VertexScan {
  double max_abs_coordinate = 0.0;
  std::int32_t first_non_finite = -1;
};
VertexScan scanVertices(const MeshView& view);

}  // namespace grabcut3d
