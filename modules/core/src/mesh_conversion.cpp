#include "grabcut3d/mesh_conversion.h"

#include <cstring>
#include <limits>
#include <string>

#include <pcl/PCLPointField.h>
#include <pcl/io/vtk_lib_io.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "grabcut3d/error.h"

namespace grabcut3d {

namespace {

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& field : cloud.fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

double readScalar(const std::uint8_t* data, std::uint8_t datatype) {
  if (datatype == pcl::PCLPointField::FLOAT32) {
    float value;
    std::memcpy(&value, data, sizeof value);
    return value;
  }
  double value;
  std::memcpy(&value, data, sizeof value);
  return value;
}

}  // namespace

MeshArrays meshArraysFromPolygonMesh(const pcl::PolygonMesh& mesh) {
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
  MeshArrays arrays;
  arrays.points.resize(num_points);
  for (std::size_t i = 0; i < num_points; ++i) {
    const std::uint8_t* point = cloud.data.data() + i * cloud.point_step;
    for (int axis = 0; axis < 3; ++axis) {
      arrays.points[i][axis] =
          static_cast<float>(readScalar(point + axes[axis]->offset, axes[axis]->datatype));
    }
  }
  std::size_t total = 0;
  for (const pcl::Vertices& polygon : mesh.polygons) total += polygon.vertices.size();
  arrays.face_vertices.reserve(total);
  arrays.face_offsets.reserve(mesh.polygons.size() + 1);
  for (std::size_t f = 0; f < mesh.polygons.size(); ++f) {
    for (std::uint32_t v : mesh.polygons[f].vertices) {
      if (v >= num_points) {
        throw Error("mesh: face " + std::to_string(f) + " names vertex " + std::to_string(v) +
                    ", outside the " + std::to_string(num_points) + " vertices");
      }
      arrays.face_vertices.push_back(static_cast<std::int32_t>(v));
    }
    arrays.face_offsets.push_back(static_cast<std::int64_t>(arrays.face_vertices.size()));
  }
  return arrays;
}

MeshArrays meshArraysFromPolyData(vtkPolyData* polydata) {
  if (!polydata) throw Error("mesh: no polydata given");
  MeshArrays arrays;
  const vtkIdType num_points = polydata->GetNumberOfPoints();
  arrays.points.resize(num_points);
  for (vtkIdType i = 0; i < num_points; ++i) {
    double p[3];
    polydata->GetPoint(i, p);
    arrays.points[i] = Eigen::Vector3d(p[0], p[1], p[2]).cast<float>();
  }
  vtkCellArray* polys = polydata->GetPolys();
  if (!polys) return arrays;
  arrays.face_offsets.reserve(polys->GetNumberOfCells() + 1);
  arrays.face_vertices.reserve(polys->GetNumberOfConnectivityIds());
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);) {
    for (vtkIdType k = 0; k < size; ++k)
      arrays.face_vertices.push_back(static_cast<std::int32_t>(ids[k]));
    arrays.face_offsets.push_back(static_cast<std::int64_t>(arrays.face_vertices.size()));
  }
  return arrays;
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
