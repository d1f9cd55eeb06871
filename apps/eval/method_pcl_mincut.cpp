#include <algorithm>

#include <pcl/segmentation/min_cut_segmentation.h>

#include "methods.h"

namespace grabcut3d::eval {

Method pclMinCut(const MinCutOptions& options) {
  return [options](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    Prediction prediction;
    prediction.points.assign(scene.points.size(), 0);
    const std::vector<std::int32_t> region = boxRegion(scene, boxes);
    if (region.size() < 2) return prediction;
    const PinholeCamera& camera = boxes.front().camera;
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::int32_t i : region) {
      const Eigen::Vector3d c = camera.toCamera(scene.points[i]);
      cloud->push_back(pcl::PointXYZ(float(c.x()), float(c.y()), float(c.z())));
      centroid += c;
    }
    centroid /= double(region.size());
    const PixelRect& r = boxes.front().rect;
    const double half_side =
        0.5 * std::max((r.u_max - r.u_min) / camera.fx, (r.v_max - r.v_min) / camera.fy);
    auto foreground = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    foreground->push_back(
        pcl::PointXYZ(float(centroid.x()), float(centroid.y()), float(centroid.z())));

    pcl::MinCutSegmentation<pcl::PointXYZ> mincut;
    mincut.setInputCloud(cloud);
    mincut.setForegroundPoints(foreground);
    mincut.setRadius(options.radius_factor * half_side * centroid.z());
    mincut.setSigma(options.sigma * scene.scale);
    mincut.setNumberOfNeighbours(std::min<int>(options.neighbours, int(region.size()) - 1));
    mincut.setSourceWeight(options.source_weight);
    std::vector<pcl::PointIndices> clusters;
    mincut.extract(clusters);
    if (clusters.size() > 1)
      for (int k : clusters[1].indices) prediction.points[region[k]] = 1;
    return prediction;
  };
}

}  // namespace grabcut3d::eval
