#include <map>

#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include "grabcut3d/evaluation/prompt_protocol.h"
#include "methods.h"

namespace grabcut3d::eval {

Method pclLccp(const LccpOptions& options) {
  return [options](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    Prediction prediction;
    prediction.points.assign(scene.points.size(), 0);
    const BoxPrompt& box = boxes.front();
    const BoxPrompt region_box = jitterBox(box, 0, 0, 1 + 2 * options.margin);
    const BoxPrompt core_box = jitterBox(box, 0, 0, 1 + options.margin);  // inner half of ring
    const std::vector<std::int32_t> region = boxRegion(scene, {region_box});
    if (region.size() < 10) return prediction;

    using PointT = pcl::PointXYZRGBA;
    auto cloud = std::make_shared<pcl::PointCloud<PointT>>();
    for (std::int32_t i : region) {
      const Eigen::Vector3d c = box.camera.toCamera(scene.points[i]);
      PointT p;
      p.x = float(c.x()), p.y = float(c.y()), p.z = float(c.z());
      if (scene.organized) {
        p.rgba = (*scene.organized)[i].rgba;
      } else {
        p.r = p.g = p.b = 255, p.a = 255;
      }
      cloud->push_back(p);
    }
    const float voxel = float(options.voxel * scene.scale),
                seed = float(options.seed * scene.scale);
    pcl::SupervoxelClustering<PointT> supervoxels(voxel, seed);
    supervoxels.setUseSingleCameraTransform(scene.organized != nullptr);
    supervoxels.setInputCloud(cloud);
    supervoxels.setColorImportance(0.0f);
    supervoxels.setSpatialImportance(1.0f);
    supervoxels.setNormalImportance(4.0f);
    std::map<std::uint32_t, pcl::Supervoxel<PointT>::Ptr> clusters;
    supervoxels.extract(clusters);
    if (clusters.empty()) return prediction;
    std::multimap<std::uint32_t, std::uint32_t> adjacency;
    supervoxels.getSupervoxelAdjacency(adjacency);

    pcl::LCCPSegmentation<PointT> lccp;
    lccp.setConcavityToleranceThreshold(float(options.concavity_tolerance));
    lccp.setSanityCheck(options.sanity_criterion);
    lccp.setSmoothnessCheck(true, voxel, seed, float(options.smoothness));
    lccp.setKFactor(std::uint32_t(options.k_factor));
    lccp.setMinSegmentSize(3);
    lccp.setInputSupervoxels(clusters, adjacency);
    lccp.segment();
    pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = supervoxels.getLabeledCloud();
    lccp.relabelCloud(*labelled);

    // Per segment: points, points inside the box, points in the outer half of the ring.
    struct Count {
      std::size_t all = 0, inside = 0, edge = 0;
    };
    std::map<std::uint32_t, Count> counts;
    std::vector<std::uint32_t> labels(region.size(), 0);
    for (std::size_t k = 0; k < region.size(); ++k) {
      labels[k] = (*labelled)[k].label;
      if (labels[k] == 0) continue;  // not assigned to a supervoxel
      const Eigen::Vector3d& p = scene.points[region[k]];
      Count& c = counts[labels[k]];
      ++c.all;
      bool in = true;
      for (const BoxPrompt& b : boxes) in = in && b.contains(p);
      c.inside += in;
      c.edge += !core_box.contains(p);
    }
    for (std::size_t k = 0; k < region.size(); ++k) {
      if (labels[k] == 0) continue;
      const Count& c = counts[labels[k]];
      prediction.points[region[k]] = 2 * c.inside > c.all && c.edge == 0;
    }
    return prediction;
  };
}

}  // namespace grabcut3d::eval
