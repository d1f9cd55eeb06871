#include "grabcut3d/mesh/mesh_view.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <pcl/PCLPointField.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "grabcut3d/algorithm/detail/mesh_errors.h"
#include "grabcut3d/algorithm/detail/polygon_geometry.h"
#include "grabcut3d/algorithm/error.h"
#include "mesh_view_access.h"

namespace grabcut3d {

namespace {

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

void requireIndexableVertexCount(std::size_t count) {
  if (count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error("mesh: " + std::to_string(count) + " vertices; at most 2^31 - 1 are supported");
}

void requireIndexableFaceCount(std::int64_t count) {
  if (count > std::numeric_limits<std::int32_t>::max())
    throw Error("mesh: " + std::to_string(count) + " faces; at most 2^31 - 1 are supported");
}

// Points the view cannot read in place, as floats it can.
void useConvertedPoints(MeshView& view, std::vector<Eigen::Vector3f> points) {
  auto owned = std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(points));
  view.point_data = reinterpret_cast<const std::uint8_t*>(owned->data());
  view.point_stride = sizeof(Eigen::Vector3f);
  view.axis_offsets = {0, sizeof(float), 2 * sizeof(float)};
  view.point_type = MeshView::Scalar::Float32;
  view.converted_points = std::move(owned);
}

}  // namespace

MeshView viewOfPolyData(vtkPolyData* polydata) {
  if (!polydata) throw Error("mesh: no polydata given");
  MeshView view;
  vtkPoints* points = polydata->GetPoints();
  const vtkIdType num_points = points ? points->GetNumberOfPoints() : 0;
  requireIndexableVertexCount(static_cast<std::size_t>(num_points));
  view.num_points = static_cast<std::int32_t>(num_points);
  if (num_points > 0) {
    vtkDataArray* data = points->GetData();
    if (auto* floats = vtkFloatArray::SafeDownCast(data)) {
      view.point_data = reinterpret_cast<const std::uint8_t*>(floats->GetPointer(0));
      view.point_stride = 3 * sizeof(float);
      view.axis_offsets = {0, sizeof(float), 2 * sizeof(float)};
      view.point_type = MeshView::Scalar::Float32;
    } else if (auto* doubles = vtkDoubleArray::SafeDownCast(data)) {
      view.point_data = reinterpret_cast<const std::uint8_t*>(doubles->GetPointer(0));
      view.point_stride = 3 * sizeof(double);
      view.axis_offsets = {0, sizeof(double), 2 * sizeof(double)};
      view.point_type = MeshView::Scalar::Float64;
    } else {
      std::vector<Eigen::Vector3f> converted(static_cast<std::size_t>(num_points));
      for (vtkIdType i = 0; i < num_points; ++i) {
        double p[3];
        points->GetPoint(i, p);
        converted[i] = Eigen::Vector3d(p[0], p[1], p[2]).cast<float>();
      }
      useConvertedPoints(view, std::move(converted));
    }
  }
  vtkCellArray* polys = polydata->GetPolys();
  view.face_layout = MeshView::FaceLayout::Csr;
  view.num_faces = polys ? polys->GetNumberOfCells() : 0;
  requireIndexableFaceCount(view.num_faces);
  if (view.num_faces > 0) {
    if (polys->IsStorage64Bit()) {
      view.offsets = polys->GetOffsetsArray64()->GetPointer(0);
      view.indices = polys->GetConnectivityArray64()->GetPointer(0);
      view.offset_type = view.index_type = MeshView::Integer::Int64;
    } else {
      view.offsets = polys->GetOffsetsArray32()->GetPointer(0);
      view.indices = polys->GetConnectivityArray32()->GetPointer(0);
      view.offset_type = view.index_type = MeshView::Integer::Int32;
    }
  }
  return view;
}

MeshView viewOfPolygonMesh(const pcl::PolygonMesh& mesh) {
  const pcl::PCLPointCloud2& cloud = mesh.cloud;
  const pcl::PCLPointField* axes[3] = {findField(cloud, "x"), findField(cloud, "y"),
                                       findField(cloud, "z")};
  for (const pcl::PCLPointField* field : axes) {
    if (!field || (field->datatype != pcl::PCLPointField::FLOAT32 &&
                   field->datatype != pcl::PCLPointField::FLOAT64)) {
      throw Error("mesh: the vertex cloud needs float or double fields x, y and z");
    }
  }
  const std::size_t num_points = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (num_points > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      cloud.data.size() < num_points * cloud.point_step) {
    throw Error("mesh: the vertex cloud's data is shorter than its " + std::to_string(num_points) +
                " points");
  }
  for (const pcl::PCLPointField* field : axes) {
    const std::size_t bytes = field->datatype == pcl::PCLPointField::FLOAT32 ? 4 : 8;
    if (num_points > 0 && field->offset + bytes > cloud.point_step) {
      throw Error("mesh: the vertex cloud's field " + field->name + " lies outside its " +
                  std::to_string(cloud.point_step) + "-byte points");
    }
  }
  MeshView view;
  view.num_points = static_cast<std::int32_t>(num_points);
  view.point_data = cloud.data.data();
  view.point_stride = cloud.point_step;
  view.axis_offsets = {axes[0]->offset, axes[1]->offset, axes[2]->offset};
  const bool all_float = axes[0]->datatype == pcl::PCLPointField::FLOAT32 &&
                         axes[1]->datatype == axes[0]->datatype &&
                         axes[2]->datatype == axes[0]->datatype;
  const bool all_double = axes[0]->datatype == pcl::PCLPointField::FLOAT64 &&
                          axes[1]->datatype == axes[0]->datatype &&
                          axes[2]->datatype == axes[0]->datatype;
  view.point_type = all_double ? MeshView::Scalar::Float64 : MeshView::Scalar::Float32;
  if (!all_float && !all_double) {
    // Mixed float and double axes: read each as its own type once.
    std::vector<Eigen::Vector3f> converted(num_points);
    for (std::size_t i = 0; i < num_points; ++i) {
      const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
      for (int axis = 0; axis < 3; ++axis) {
        if (axes[axis]->datatype == pcl::PCLPointField::FLOAT32) {
          float value;
          std::memcpy(&value, point + axes[axis]->offset, sizeof value);
          converted[i][axis] = value;
        } else {
          double value;
          std::memcpy(&value, point + axes[axis]->offset, sizeof value);
          converted[i][axis] = static_cast<float>(value);
        }
      }
    }
    useConvertedPoints(view, std::move(converted));
  }
  view.face_layout = MeshView::FaceLayout::PolygonList;
  view.num_faces = static_cast<std::int64_t>(mesh.polygons.size());
  requireIndexableFaceCount(view.num_faces);
  view.polygons = mesh.polygons.data();
  return view;
}

MeshView viewOfMeshArrays(const MeshArrays& mesh) {
  if (mesh.face_offsets.empty() || mesh.face_offsets.front() != 0 ||
      mesh.face_offsets.back() != static_cast<std::int64_t>(mesh.face_vertices.size())) {
    throw Error("mesh: face offsets do not span the face vertex list");
  }
  MeshView view;
  view.num_points = mesh.numPoints();
  view.point_data = reinterpret_cast<const std::uint8_t*>(mesh.points.data());
  view.point_stride = sizeof(Eigen::Vector3f);
  view.axis_offsets = {0, sizeof(float), 2 * sizeof(float)};
  view.point_type = MeshView::Scalar::Float32;
  view.face_layout = MeshView::FaceLayout::Csr;
  view.num_faces = mesh.numFaces();
  view.offsets = mesh.face_offsets.data();
  view.offset_type = MeshView::Integer::Int64;
  view.indices = mesh.face_vertices.data();
  view.index_type = MeshView::Integer::Int32;
  return view;
}

MeshArrays toMeshArrays(const MeshView& view) {
  MeshArrays arrays;
  detail::visitMeshView(view, [&](const auto& points, const auto& faces) {
    arrays.points.resize(static_cast<std::size_t>(view.num_points));
    for (std::int32_t v = 0; v < view.num_points; ++v) arrays.points[v] = points[v];
    std::int64_t total = 0;
    for (std::int64_t f = 0; f < view.num_faces; ++f) total += faces.size(f);
    arrays.face_offsets.resize(static_cast<std::size_t>(view.num_faces) + 1);
    arrays.face_vertices.resize(static_cast<std::size_t>(total));
    std::int64_t next = 0;
    for (std::int64_t f = 0; f < view.num_faces; ++f) {
      const auto corners = faces.corners(f);
      const std::int64_t size = faces.size(f);
      for (std::int64_t k = 0; k < size; ++k) {
        const std::int64_t v = corners[k];
        if (v < 0 || v >= view.num_points) detail::throwVertexOutOfRange(f, v, view.num_points);
        arrays.face_vertices[next++] = static_cast<std::int32_t>(v);
      }
      arrays.face_offsets[f + 1] = next;
    }
  });
  return arrays;
}

Eigen::Vector3d faceCentroid(const MeshView& view, std::int64_t face) {
  if (face < 0 || face >= view.num_faces) {
    throw Error("mesh: face " + std::to_string(face) + " of a mesh of " +
                std::to_string(view.num_faces) + " faces");
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  detail::visitMeshView(view, [&](const auto& points, const auto& faces) {
    const std::int64_t size = faces.size(face);
    if (size < 3) detail::throwTooFewCorners(face, size);
    const auto corners = faces.corners(face);
    for (std::int64_t k = 0; k < size; ++k) {
      const std::int64_t v = corners[k];
      if (v < 0 || v >= view.num_points) detail::throwVertexOutOfRange(face, v, view.num_points);
    }
    centroid = detail::polygonCentroid(size, [&](std::int64_t k) -> Eigen::Vector3d {
      return points[corners[k]].template cast<double>();
    });
  });
  return centroid;
}

VertexScan scanVertices(const MeshView& view) {
  VertexScan scan;
  detail::visitMeshView(view, [&](const auto& points, const auto&) {
    float largest = 0.0f;
    for (std::int32_t v = 0; v < view.num_points; ++v) {
      const Eigen::Vector3f p = points[v];
      if (!p.allFinite()) {
        if (scan.first_non_finite < 0) scan.first_non_finite = v;
        continue;
      }
      largest = std::max(largest, p.cwiseAbs().maxCoeff());
    }
    scan.max_abs_coordinate = largest;
  });
  return scan;
}

}  // namespace grabcut3d
