#include "grabcut3d/mesh/mesh_conversion.h"

#include <cstring>
#include <limits>
#include <string>

#include <pcl/PCLPointField.h>
#include <pcl/io/vtk_lib_io.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d {

// Both read their source in place (mesh_view.h) and copy it once.
MeshArrays meshArraysFromPolygonMesh(const pcl::PolygonMesh& mesh) {
  return toMeshArrays(viewOfPolygonMesh(mesh));
}

MeshArrays meshArraysFromPolyData(vtkPolyData* polydata) {
  return toMeshArrays(viewOfPolyData(polydata));
}

pcl::PolygonMesh polygonMeshFromArrays(const MeshArrays& arrays) {
  pcl::PolygonMesh mesh;
  pcl::PCLPointCloud2& cloud = mesh.cloud;
  for (int axis = 0; axis < 3; ++axis) {
    pcl::PCLPointField field;
    field.name = std::string(1, "xyz"[axis]);
    field.offset = static_cast<std::uint32_t>(axis * sizeof(float));
    field.datatype = pcl::PCLPointField::FLOAT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.point_step = 3 * sizeof(float);
  cloud.width = static_cast<std::uint32_t>(arrays.points.size());
  cloud.height = 1;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.resize(static_cast<std::size_t>(cloud.row_step));
  for (std::size_t i = 0; i < arrays.points.size(); ++i) {
    std::memcpy(cloud.data.data() + i * cloud.point_step, arrays.points[i].data(),
                3 * sizeof(float));
  }
  mesh.polygons.resize(arrays.numFaces());
  for (std::int32_t f = 0; f < arrays.numFaces(); ++f) {
    mesh.polygons[f].vertices.assign(arrays.face_vertices.begin() + arrays.face_offsets[f],
                                     arrays.face_vertices.begin() + arrays.face_offsets[f + 1]);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> polyDataFromPolygonMesh(const pcl::PolygonMesh& mesh) {
  vtkSmartPointer<vtkPolyData> polydata;
  pcl::io::mesh2vtk(mesh, polydata);
  return polydata;
}

vtkSmartPointer<vtkPolyData> polyDataFromArrays(const MeshArrays& arrays) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(arrays.numPoints());
  for (std::int32_t v = 0; v < arrays.numPoints(); ++v)
    points->SetPoint(v, arrays.points[v].x(), arrays.points[v].y(), arrays.points[v].z());
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(arrays.face_offsets.size()));
  for (std::size_t k = 0; k < arrays.face_offsets.size(); ++k)
    offsets->SetValue(static_cast<vtkIdType>(k), arrays.face_offsets[k]);
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(arrays.face_vertices.size()));
  for (std::size_t k = 0; k < arrays.face_vertices.size(); ++k)
    connectivity->SetValue(static_cast<vtkIdType>(k), arrays.face_vertices[k]);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetPolys(polys);
  return polydata;
}

pcl::PolygonMesh extractFaces(const pcl::PolygonMesh& mesh, const std::vector<std::uint8_t>& keep) {
  if (keep.size() != mesh.polygons.size()) {
    throw Error("extract faces: " + std::to_string(keep.size()) + " labels for " +
                std::to_string(mesh.polygons.size()) + " faces");
  }
  const std::size_t num_points = static_cast<std::size_t>(mesh.cloud.width) * mesh.cloud.height;
  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> new_index(num_points, kUnused);
  pcl::PolygonMesh object;
  object.header = mesh.header;
  std::uint32_t used = 0;
  for (std::size_t f = 0; f < mesh.polygons.size(); ++f) {
    if (!keep[f]) continue;
    pcl::Vertices polygon;
    polygon.vertices.reserve(mesh.polygons[f].vertices.size());
    for (std::uint32_t v : mesh.polygons[f].vertices) {
      if (v >= num_points)
        throw Error("extract faces: face " + std::to_string(f) + " is out of range");
      if (new_index[v] == kUnused) new_index[v] = used++;
      polygon.vertices.push_back(new_index[v]);
    }
    object.polygons.push_back(std::move(polygon));
  }
  pcl::PCLPointCloud2& cloud = object.cloud;
  cloud.header = mesh.cloud.header;
  cloud.fields = mesh.cloud.fields;
  cloud.point_step = mesh.cloud.point_step;
  cloud.is_bigendian = mesh.cloud.is_bigendian;
  cloud.is_dense = mesh.cloud.is_dense;
  cloud.width = used;
  cloud.height = 1;
  cloud.row_step = cloud.point_step * used;
  cloud.data.resize(static_cast<std::size_t>(cloud.row_step));
  for (std::size_t v = 0; v < num_points; ++v) {
    if (new_index[v] == kUnused) continue;
    std::memcpy(cloud.data.data() + std::size_t(new_index[v]) * cloud.point_step,
                mesh.cloud.data.data() + v * mesh.cloud.point_step, cloud.point_step);
  }
  return object;
}

}  // namespace grabcut3d
