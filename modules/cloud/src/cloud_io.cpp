#include "grabcut3d/cloud_io.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include "grabcut3d/error.h"
#include "grabcut3d/io.h"

namespace grabcut3d {

namespace {

bool hasField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  return std::any_of(cloud.fields.begin(), cloud.fields.end(),
                     [&](const pcl::PCLPointField& field) { return field.name == name; });
}

}  // namespace

pcl::PointCloud<pcl::PointXYZRGBA> loadOrganizedPCD(const std::string& path) {
  requireReadableFile(path);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(path, blob) != 0) throw Error(path + ": not a readable PCD file");
  if (!hasField(blob, "x") || !hasField(blob, "y") || !hasField(blob, "z"))
    throw Error(path + ": the PCD has no x, y, z fields");
  if (blob.height <= 1)
    throw Error(path + ": not an organized cloud (" + std::to_string(blob.width) + " x " +
                std::to_string(blob.height) +
                " points); expected a depth frame (width x height, height > 1)");
  pcl::PointCloud<pcl::PointXYZRGBA> frame;
  if (hasField(blob, "rgba") || hasField(blob, "rgb")) {
    pcl::fromPCLPointCloud2(blob, frame);
  } else {
    // Without colours: through x, y, z alone, so PCL does not warn about the missing field.
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::fromPCLPointCloud2(blob, xyz);
    pcl::copyPointCloud(xyz, frame);
    for (auto& p : frame) p.r = p.g = p.b = 0, p.a = 255;
  }
  return frame;
}

std::vector<std::string> listPCDFiles(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(folder, error)) throw Error(folder + ": no such folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.path().extension() == ".pcd" && entry.is_regular_file())
      files.push_back(entry.path().string());
  if (error) throw Error(folder + ": cannot be listed (" + error.message() + ")");
  if (files.empty()) throw Error(folder + ": no .pcd file in the folder");
  std::sort(files.begin(), files.end());
  return files;
}

void savePCD(const std::string& path, const pcl::PCLPointCloud2& cloud) {
  writeFileAtomically(path, [&](const std::string& temporary) {
    if (cloud.width * cloud.height == 0) {
      std::ofstream out(temporary, std::ios::binary);
      out << pcl::PCDWriter().generateHeaderBinary(cloud, Eigen::Vector4f::Zero(),
                                                   Eigen::Quaternionf::Identity())
          << "DATA binary\n";
      if (!out) throw Error(path + ": cannot be written");
      return;
    }
    if (pcl::PCDWriter().writeBinary(temporary, cloud) != 0)
      throw Error(path + ": cannot be written as PCD");
  });
}

}  // namespace grabcut3d
