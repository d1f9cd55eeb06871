#pragma once

#include <string>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace grabcut3d {

/// An organized depth frame from a PCD file (any PCD encoding): x, y, z and, when the file has
/// them, its colours (rgb or rgba; black otherwise). Throws grabcut3d::Error naming the file
/// when it is missing or unreadable, not a PCD, has no x, y, z fields, or is not organized
/// (height 1: a list of points, not a frame).
pcl::PointCloud<pcl::PointXYZRGBA> loadOrganizedPCD(const std::string& path);

/// The .pcd files of a folder, sorted by name (the frames of a capture, in order). Throws
/// grabcut3d::Error naming the folder when it does not exist or holds no .pcd file.
std::vector<std::string> listPCDFiles(const std::string& folder);

/// Saves a cloud as binary PCD, atomically (writeFileAtomically); an empty cloud gives a valid
/// PCD of 0 points (PCL's writer refuses those). Throws Error naming the path.
void savePCD(const std::string& path, const pcl::PCLPointCloud2& cloud);
template <typename PointT>
void savePCD(const std::string& path, const pcl::PointCloud<PointT>& cloud) {
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(cloud, blob);
  savePCD(path, blob);
}

}  // namespace grabcut3d
