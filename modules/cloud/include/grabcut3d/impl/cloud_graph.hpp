#pragma once

#include <type_traits>

#include <pcl/common/io.h>
#include <pcl/type_traits.h>

#include "grabcut3d/cloud_graph.h"

namespace grabcut3d {

template <typename PointT>
CloudGraph buildCloudGraph(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices,
                           const CloudGraphOptions& options) {
  if constexpr (std::is_same_v<PointT, pcl::PointXYZ>) {
    return buildCloudGraph(cloud, static_cast<const pcl::PointCloud<pcl::Normal>*>(nullptr),
                           indices, options);
  } else {
    // Only coordinates (and normals) enter the graph: one copy keeps the builder untemplated.
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::copyPointCloud(cloud, xyz);
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      pcl::PointCloud<pcl::Normal> normals;
      pcl::copyPointCloud(cloud, normals);
      return buildCloudGraph(xyz, &normals, indices, options);
    } else {
      return buildCloudGraph(xyz, nullptr, indices, options);
    }
  }
}

}  // namespace grabcut3d
