#include "grabcut3d/mesh/mesh_colours.h"

#include <cstring>
#include <string>

#include <pcl/common/io.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "grabcut3d/algorithm/detail/mesh_errors.h"
#include "grabcut3d/algorithm/error.h"
#include "mesh_view_access.h"

namespace grabcut3d {

std::vector<Eigen::Vector3f> vertexColours(const pcl::PCLPointCloud2& cloud) {
  int index = pcl::getFieldIndex(cloud, "rgb");
  if (index < 0) index = pcl::getFieldIndex(cloud, "rgba");
  if (index < 0) return {};
  const pcl::PCLPointField& field = cloud.fields[index];
  if (field.datatype != pcl::PCLPointField::FLOAT32 && field.datatype != pcl::PCLPointField::UINT32)
    return {};  // not PCL's packed colour
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (n > 0 && (field.offset + 4 > cloud.point_step || cloud.data.size() < n * cloud.point_step))
    throw Error("mesh: the vertex cloud's field " + field.name + " lies outside its points");
  std::vector<Eigen::Vector3f> colours(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t bgra[4];
    std::memcpy(bgra, cloud.data.data() + i * cloud.point_step + field.offset, sizeof bgra);
    colours[i] = Eigen::Vector3f(bgra[2], bgra[1], bgra[0]) / 255.0f;
  }
  return colours;
}

std::vector<Eigen::Vector3f> vertexColours(vtkPolyData* polydata) {
  if (!polydata || !polydata->GetPointData()) return {};
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(polydata->GetPointData()->GetScalars());
  if (!scalars || (scalars->GetNumberOfComponents() != 3 && scalars->GetNumberOfComponents() != 4))
    return {};
  const vtkIdType n = polydata->GetNumberOfPoints();
  if (scalars->GetNumberOfTuples() != n) return {};
  std::vector<Eigen::Vector3f> colours(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) {
    colours[i] = Eigen::Vector3f(scalars->GetValue(i * scalars->GetNumberOfComponents()),
                                 scalars->GetValue(i * scalars->GetNumberOfComponents() + 1),
                                 scalars->GetValue(i * scalars->GetNumberOfComponents() + 2)) /
                 255.0f;
  }
  return colours;
}

std::vector<Eigen::Vector3f> faceColours(const MeshView& view,
                                         const std::vector<Eigen::Vector3f>& vertex_colours,
                                         const std::vector<std::int32_t>& faces) {
  if (vertex_colours.empty()) return {};
  if (vertex_colours.size() != static_cast<std::size_t>(view.num_points))
    throw Error("mesh: " + std::to_string(vertex_colours.size()) + " vertex colours for " +
                std::to_string(view.num_points) + " vertices");
  const std::size_t count = faces.empty() ? static_cast<std::size_t>(view.num_faces) : faces.size();
  std::vector<Eigen::Vector3f> colours(count, Eigen::Vector3f::Zero());
  detail::visitMeshView(view, [&](const auto&, const auto& mesh_faces) {
    for (std::size_t k = 0; k < count; ++k) {
      const std::int64_t f = faces.empty() ? static_cast<std::int64_t>(k) : faces[k];
      if (f < 0 || f >= view.num_faces)
        throw Error("mesh: face " + std::to_string(f) + " is outside the " +
                    std::to_string(view.num_faces) + " faces");
      const auto corners = mesh_faces.corners(f);
      const std::int64_t size = mesh_faces.size(f);
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (std::int64_t c = 0; c < size; ++c) {
        const std::int64_t v = corners[c];
        if (v < 0 || v >= view.num_points) detail::throwVertexOutOfRange(f, v, view.num_points);
        sum += vertex_colours[v];
      }
      if (size > 0) colours[k] = sum / static_cast<float>(size);
    }
  });
  return colours;
}

}  // namespace grabcut3d
