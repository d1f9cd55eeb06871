#pragma once

#include <cstdint>
#include <vector>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d {

/// An organized cloud (one depth frame, width x height, point (u, v) at index v * width + u)
/// meshed by pcl::OrganizedFastMesh (TRIANGLE_ADAPTIVE_CUT: each pixel quad is split along its
/// shorter diagonal, triangles across depth jumps left out). Vertex i is pixel i, so per-vertex
/// results map back to pixels unchanged. Invalid pixels (a non-finite coordinate, or
/// valid[i] == 0 when a mask is given) are stored as (0, 0, 0) and used by no face.
/// `valid` is empty (finite points) or has one entry per pixel. Throws grabcut3d::Error for a
/// cloud that is not organized, a mask of the wrong size, or a frame that gives no face.
MeshArrays organizedMeshArrays(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                               const std::vector<std::uint8_t>& valid = {});
template <typename PointT>
MeshArrays organizedMeshArrays(const pcl::PointCloud<PointT>& cloud,
                               const std::vector<std::uint8_t>& valid = {});

/// The same faces as a pcl::PolygonMesh whose cloud keeps every field of the frame (colours
/// for the PLY) with vertex i = pixel i, invalid pixels at (0, 0, 0).
template <typename PointT>
pcl::PolygonMesh organizedPolygonMesh(const pcl::PointCloud<PointT>& cloud,
                                      const std::vector<std::uint8_t>& valid = {});

}  // namespace grabcut3d

#include "grabcut3d/cloud/impl/organized_mesh.hpp"
