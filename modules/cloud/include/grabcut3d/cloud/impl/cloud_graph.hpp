#pragma once

#include <type_traits>

#include <pcl/common/io.h>
#include <pcl/type_traits.h>

#include "grabcut3d/cloud/cloud_graph.h"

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
    CloudGraph result;
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      pcl::PointCloud<pcl::Normal> normals;
      pcl::copyPointCloud(cloud, normals);
      result = buildCloudGraph(xyz, &normals, indices, options);
    } else {
      result = buildCloudGraph(xyz, nullptr, indices, options);
    }
    if constexpr (pcl::traits::has_color_v<PointT>) {
      // The colour term's per-node colours (Parameters::Colour::weight).
      result.graph.colours.resize(result.point_of_node.size());
      for (std::size_t k = 0; k < result.point_of_node.size(); ++k) {
        const PointT& p = cloud[result.point_of_node[k]];
        result.graph.colours[k] = Eigen::Vector3f(p.r, p.g, p.b) / 255.0f;
      }
    }
    return result;
  }
}

}  // namespace grabcut3d
