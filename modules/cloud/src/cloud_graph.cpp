#include "grabcut3d/cloud/cloud_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <pcl/features/integral_image_normal.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

void validateOptions(const CloudGraphOptions& options) {
  if (options.k < 1)
    throw Error("cloud graph: k must be at least 1, got " + std::to_string(options.k));
  if (!(options.radius >= 0.0) || !std::isfinite(options.radius))
    throw Error("cloud graph: radius must be finite and >= 0, got " +
                std::to_string(options.radius));
  if (options.normal_k < 3)
    throw Error("cloud graph: normal_k must be at least 3, got " +
                std::to_string(options.normal_k));
  if (!(options.normal_smoothing_size > 0.0f) || !(options.max_depth_change_factor > 0.0f))
    throw Error("cloud graph: normal_smoothing_size and max_depth_change_factor must be > 0");
  if (options.viewpoint && !options.viewpoint->allFinite())
    throw Error("cloud graph: the viewpoint is not finite");
}

bool isFinite(const pcl::PointXYZ& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// A unit normal, or zero when `n` is not finite or has no length.
Eigen::Vector3d unitOrZero(const pcl::Normal& n) {
  const Eigen::Vector3d v(n.normal_x, n.normal_y, n.normal_z);
  const double length = v.norm();
  if (!std::isfinite(length) || length < 1e-12) return Eigen::Vector3d::Zero();
  return v / length;
}

/// The nodes: finite points of `indices` (or of the cloud), in increasing cloud index.
void selectNodes(const pcl::PointCloud<pcl::PointXYZ>& cloud, const pcl::Indices* indices,
                 CloudGraph& result) {
  const std::size_t size = cloud.size();
  std::vector<std::uint8_t> chosen(size, indices ? 0 : 1);
  if (indices) {
    for (std::size_t k = 0; k < indices->size(); ++k) {
      const auto index = (*indices)[k];
      if (index < 0 || static_cast<std::size_t>(index) >= size)
        throw Error("cloud graph: index " + std::to_string(k) + " (" + std::to_string(index) +
                    ") is outside the cloud of " + std::to_string(size) + " points");
      chosen[index] = 1;
    }
  }
  result.node_of_point.assign(size, -1);
  for (std::size_t i = 0; i < size; ++i) {
    if (!chosen[i] || !isFinite(cloud[i])) continue;
    result.node_of_point[i] = static_cast<std::int32_t>(result.point_of_node.size());
    result.point_of_node.push_back(static_cast<std::int32_t>(i));
  }
}

/// Both directions of every neighbour relation found by the search; assignLinks merges the
/// pairs found from both ends, which makes the kNN graph its symmetric closure.
LinkList neighbourLinks(const SurfaceGraph& graph, const pcl::search::KdTree<pcl::PointXYZ>& tree,
                        const CloudGraphOptions& options) {
  const std::int32_t n = graph.numNodes();
  LinkList links;
  pcl::Indices found;
  std::vector<float> squared;
  for (std::int32_t i = 0; i < n; ++i) {
    if (options.radius > 0.0) {
      tree.radiusSearch(static_cast<pcl::index_t>(i), options.radius, found, squared);
    } else {
      tree.nearestKSearch(static_cast<pcl::index_t>(i), std::min(options.k + 1, n), found, squared);
    }
    for (const auto j : found) {
      if (j == i) continue;
      // In double from the stored positions: the same value from both ends.
      const double distance = (graph.positions[i] - graph.positions[j]).norm();
      links.source.push_back(i), links.target.push_back(j), links.geodesic.push_back(distance);
      links.source.push_back(j), links.target.push_back(i), links.geodesic.push_back(distance);
    }
  }
  return links;
}

/// Normals of the nodes without one (zero): pcl::NormalEstimation over the nodes' own cloud.
void estimateMissingNormals(const pcl::PointCloud<pcl::PointXYZ>::Ptr& nodes,
                            const pcl::search::KdTree<pcl::PointXYZ>::Ptr& tree,
                            const CloudGraphOptions& options, CloudGraph& result) {
  SurfaceGraph& graph = result.graph;
  auto missing = std::make_shared<pcl::Indices>();
  for (std::int32_t i = 0; i < graph.numNodes(); ++i)
    if (graph.normals[i].isZero()) missing->push_back(i);
  if (missing->empty()) return;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(nodes);
  estimation.setIndices(missing);
  estimation.setSearchMethod(tree);
  estimation.setKSearch(std::min<int>(options.normal_k, graph.numNodes()));
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  for (std::size_t k = 0; k < missing->size(); ++k)
    graph.normals[(*missing)[k]] = unitOrZero(normals[k]);
}

}  // namespace

CloudGraph buildCloudGraph(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                           const pcl::PointCloud<pcl::Normal>* normals, const pcl::Indices* indices,
                           const CloudGraphOptions& options) {
  validateOptions(options);
  if (normals && normals->size() != cloud.size())
    throw Error("cloud graph: " + std::to_string(normals->size()) + " normals for " +
                std::to_string(cloud.size()) + " points");
  CloudGraph result;
  selectNodes(cloud, indices, result);
  const std::int32_t n = static_cast<std::int32_t>(result.point_of_node.size());
  if (n < 2)
    throw Error("cloud graph: " + std::to_string(n) + " finite point(s) of " +
                std::to_string(cloud.size()) + "; at least 2 are needed");

  SurfaceGraph& graph = result.graph;
  auto nodes = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  nodes->resize(n);
  graph.positions.resize(n);
  for (std::int32_t i = 0; i < n; ++i) {
    (*nodes)[i] = cloud[result.point_of_node[i]];
    graph.positions[i] = (*nodes)[i].getVector3fMap().cast<double>();
  }
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(nodes);
  assignLinks(neighbourLinks(graph, *tree, options), graph);

  graph.normals.assign(n, Eigen::Vector3d::Zero());
  if (normals) {
    for (std::int32_t i = 0; i < n; ++i)
      graph.normals[i] = unitOrZero((*normals)[result.point_of_node[i]]);
  } else {
    if (cloud.isOrganized() && options.integral_image_normals) {
      pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
      estimation.setNormalEstimationMethod(estimation.COVARIANCE_MATRIX);
      estimation.setNormalSmoothingSize(options.normal_smoothing_size);
      estimation.setMaxDepthChangeFactor(options.max_depth_change_factor);
      // Non-owning: the estimation lives only in this scope.
      estimation.setInputCloud(pcl::PointCloud<pcl::PointXYZ>::ConstPtr(
          &cloud, [](const pcl::PointCloud<pcl::PointXYZ>*) {}));
      pcl::PointCloud<pcl::Normal> organized;
      estimation.compute(organized);
      for (std::int32_t i = 0; i < n; ++i)
        graph.normals[i] = unitOrZero(organized[result.point_of_node[i]]);
    }
    // Unorganized clouds, and the pixels the integral image leaves undefined (depth edges).
    estimateMissingNormals(nodes, tree, options, result);
    // Towards the viewpoint, as LCCP orients its normals: the convexity test then reads the
    // seen side of the surface as the outside.
    const Eigen::Vector3d viewpoint =
        options.viewpoint ? *options.viewpoint : cloud.sensor_origin_.head<3>().cast<double>();
    for (std::int32_t i = 0; i < n; ++i) {
      if ((viewpoint - graph.positions[i]).dot(graph.normals[i]) < 0.0)
        graph.normals[i] = -graph.normals[i];
    }
    result.estimated_normals = n;
  }

  graph.areas.assign(n, 0.0);
  for (std::int32_t i = 0; i < n; ++i) {
    if (graph.normals[i].isZero()) ++result.undefined_normals;
    const std::int64_t degree = graph.degree(i);
    if (degree == 0) continue;
    double sum = 0.0;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) sum += graph.geodesic[k];
    const double mean = sum / double(degree);
    graph.areas[i] = mean * mean;
  }
  return result;
}

}  // namespace grabcut3d
