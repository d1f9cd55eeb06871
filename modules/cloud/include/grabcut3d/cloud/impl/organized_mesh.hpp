#pragma once

#include <cmath>
#include <type_traits>

#include <pcl/common/io.h>
#include <pcl/conversions.h>

#include "grabcut3d/cloud/organized_mesh.h"

namespace grabcut3d {

template <typename PointT>
MeshArrays organizedMeshArrays(const pcl::PointCloud<PointT>& cloud,
                               const std::vector<std::uint8_t>& valid) {
  if constexpr (std::is_same_v<PointT, pcl::PointXYZ>) {
    return organizedMeshArrays(cloud, valid);
  } else {
    // The triangulation reads only coordinates: one copy keeps the mesher untemplated.
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::copyPointCloud(cloud, xyz);
    return organizedMeshArrays(xyz, valid);
  }
}

template <typename PointT>
pcl::PolygonMesh organizedPolygonMesh(const pcl::PointCloud<PointT>& cloud,
                                      const std::vector<std::uint8_t>& valid) {
  const MeshArrays arrays = organizedMeshArrays(cloud, valid);
  pcl::PointCloud<PointT> vertices = cloud;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    auto& p = vertices[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        (!valid.empty() && !valid[i]))
      p.x = p.y = p.z = 0.0f;
  }
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  mesh.header = cloud.header;
  mesh.polygons.resize(arrays.numFaces());
  for (std::int32_t f = 0; f < arrays.numFaces(); ++f) {
    mesh.polygons[f].vertices.assign(arrays.face_vertices.begin() + arrays.face_offsets[f],
                                     arrays.face_vertices.begin() + arrays.face_offsets[f + 1]);
  }
  return mesh;
}

}  // namespace grabcut3d
