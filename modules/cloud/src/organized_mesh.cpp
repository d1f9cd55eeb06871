#include "grabcut3d/cloud/organized_mesh.h"

#include <cmath>
#include <string>

#include <pcl/surface/organized_fast_mesh.h>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

MeshArrays organizedMeshArrays(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                               const std::vector<std::uint8_t>& valid) {
  if (!cloud.isOrganized() || cloud.width < 2 || cloud.height < 2)
    throw Error("organized mesh: the cloud is not organized (" + std::to_string(cloud.width) +
                " x " + std::to_string(cloud.height) + "); expected a depth frame, height > 1");
  const std::size_t n = cloud.size();
  if (!valid.empty() && valid.size() != n)
    throw Error("organized mesh: the validity mask has " + std::to_string(valid.size()) +
                " entries for " + std::to_string(n) + " pixels");
  std::vector<std::uint8_t> usable(n);
  MeshArrays mesh;
  mesh.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = cloud[i];
    usable[i] = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
                (valid.empty() || valid[i]);
    // Invalid pixels are never used by a face; (0, 0, 0) keeps the mesh finite.
    mesh.points[i] = usable[i] ? Eigen::Vector3f(p.x, p.y, p.z) : Eigen::Vector3f::Zero();
  }

  pcl::OrganizedFastMesh<pcl::PointXYZ> mesher;
  // Non-owning: the mesher lives only in this scope.
  mesher.setInputCloud(pcl::PointCloud<pcl::PointXYZ>::ConstPtr(
      &cloud, [](const pcl::PointCloud<pcl::PointXYZ>*) {}));
  mesher.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_ADAPTIVE_CUT);
  std::vector<pcl::Vertices> polygons;
  mesher.reconstruct(polygons);
  for (const auto& polygon : polygons) {
    bool ok = polygon.vertices.size() >= 3;
    for (const auto v : polygon.vertices) ok = ok && usable[v];
    if (!ok) continue;
    for (const auto v : polygon.vertices) mesh.face_vertices.push_back(std::int32_t(v));
    mesh.face_offsets.push_back(std::int64_t(mesh.face_vertices.size()));
  }
  if (mesh.numFaces() == 0)
    throw Error("organized mesh: OrganizedFastMesh made no face (too few valid pixels)");
  return mesh;
}

}  // namespace grabcut3d
