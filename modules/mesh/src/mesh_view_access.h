// Internal: typed access to a MeshView. visitMeshView picks the accessor types once, so the
// per-vertex and per-face loops of its callers are compiled for each storage layout instead of
// branching on the layout per element.
#pragma once

#include <cstring>

#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d::detail {

/// Vertex v of a view whose coordinates are of type T, rounded to float (as MeshArrays holds
/// them).
template <typename T>
struct ViewPoints {
  const std::uint8_t* data;
  std::size_t stride;
  std::size_t ox, oy, oz;

  Eigen::Vector3f operator[](std::int64_t v) const {
    const std::uint8_t* record = data + static_cast<std::size_t>(v) * stride;
    T x, y, z;
    std::memcpy(&x, record + ox, sizeof x);
    std::memcpy(&y, record + oy, sizeof y);
    std::memcpy(&z, record + oz, sizeof z);
    return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
  }
};

/// A value of type T at byte `base` + index * sizeof(T), read with memcpy: the arrays hold
/// VTK's vtkTypeInt64 (long long) as well as our std::int64_t (long), which must not alias.
template <typename T>
T load(const std::uint8_t* base, std::int64_t index) {
  T value;
  std::memcpy(&value, base + static_cast<std::size_t>(index) * sizeof(T), sizeof value);
  return value;
}

/// The corner indices of one face: corners[k] is the vertex of corner k.
template <typename Index>
struct Corners {
  const std::uint8_t* base;
  std::int64_t operator[](std::int64_t k) const {
    return static_cast<std::int64_t>(load<Index>(base, k));
  }
};

/// Faces as offsets into a flat corner list.
template <typename Offset, typename Index>
struct CsrFaces {
  const std::uint8_t* offsets;
  const std::uint8_t* indices;

  std::int64_t offset(std::int64_t f) const {
    return static_cast<std::int64_t>(load<Offset>(offsets, f));
  }
  std::int64_t size(std::int64_t f) const { return offset(f + 1) - offset(f); }
  Corners<Index> corners(std::int64_t f) const {
    return {indices + static_cast<std::size_t>(offset(f)) * sizeof(Index)};
  }
};

/// Faces as PCL's list of index vectors.
struct PolygonListFaces {
  const pcl::Vertices* polygons;

  std::int64_t size(std::int64_t f) const {
    return static_cast<std::int64_t>(polygons[f].vertices.size());
  }
  Corners<std::uint32_t> corners(std::int64_t f) const {
    return {reinterpret_cast<const std::uint8_t*>(polygons[f].vertices.data())};
  }
};

template <typename Points, typename Visit>
void visitFaces(const MeshView& view, const Points& points, Visit&& visit) {
  using Integer = MeshView::Integer;
  if (view.face_layout == MeshView::FaceLayout::PolygonList) {
    visit(points, PolygonListFaces{view.polygons});
    return;
  }
  const auto* offsets = static_cast<const std::uint8_t*>(view.offsets);
  const auto* indices = static_cast<const std::uint8_t*>(view.indices);
  const bool offsets64 = view.offset_type == Integer::Int64;
  const bool indices64 = view.index_type == Integer::Int64;
  // With no faces there may be no arrays; a single zero offset keeps every accessor valid.
  static const std::int64_t kNoOffsets[1] = {0};
  if (view.num_faces == 0 || !offsets) {
    visit(points, CsrFaces<std::int64_t, std::int32_t>{
                      reinterpret_cast<const std::uint8_t*>(kNoOffsets), nullptr});
  } else if (offsets64 && !indices64) {
    visit(points, CsrFaces<std::int64_t, std::int32_t>{offsets, indices});
  } else if (offsets64 && indices64) {
    visit(points, CsrFaces<std::int64_t, std::int64_t>{offsets, indices});
  } else if (!offsets64 && !indices64) {
    visit(points, CsrFaces<std::int32_t, std::int32_t>{offsets, indices});
  } else {
    visit(points, CsrFaces<std::int32_t, std::int64_t>{offsets, indices});
  }
}

/// Calls visit(points, faces) with the accessors of the view's layout: points[v] is vertex v
/// (Eigen::Vector3f), faces.size(f) face f's corner count and faces.corners(f)[k] the vertex of
/// its corner k (std::int64_t, unchecked).
template <typename Visit>
void visitMeshView(const MeshView& view, Visit&& visit) {
  const auto [ox, oy, oz] = view.axis_offsets;
  if (view.point_type == MeshView::Scalar::Float32) {
    visitFaces(view, ViewPoints<float>{view.point_data, view.point_stride, ox, oy, oz}, visit);
  } else {
    visitFaces(view, ViewPoints<double>{view.point_data, view.point_stride, ox, oy, oz}, visit);
  }
}

}  // namespace grabcut3d::detail
