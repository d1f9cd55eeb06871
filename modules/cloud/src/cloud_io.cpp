#include "grabcut3d/cloud/cloud_io.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/memory_budget.h"
#include "grabcut3d/io/mesh_io.h"

namespace grabcut3d {

namespace {

bool hasField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  return std::any_of(cloud.fields.begin(), cloud.fields.end(),
                     [&](const pcl::PCLPointField& field) { return field.name == name; });
}

// The header's point count against the file size (binary: point_step bytes a point; ascii: two
// characters a value) and against the memory, before PCL allocates for it: the blob and the
// XYZRGBA frame made of it.
void checkPcdHeader(const std::string& path, pcl::PCDReader& reader) {
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_index = 0;
  if (reader.readHeader(path, header, origin, orientation, version, data_type, data_index) != 0)
    throw Error(path + ": not a readable PCD file (bad header)");
  const double points = double(header.width) * double(header.height);
  std::size_t values = 0;
  for (const pcl::PCLPointField& field : header.fields)
    values += std::max<std::uint32_t>(field.count, 1);
  std::error_code error;
  const double file_bytes = double(std::filesystem::file_size(path, error));
  const double needed = double(data_index) + (data_type == 1   ? points * double(header.point_step)
                                              : data_type == 0 ? points * double(values) * 2.0 - 1.0
                                                               : 0.0);
  if (!error && points > 0 && needed > file_bytes) {
    throw Error(path + ": the PCD header declares " + std::to_string(header.width) + " x " +
                std::to_string(header.height) + " points, which need at least " +
                std::to_string(static_cast<long long>(needed)) + " bytes, but the file has " +
                std::to_string(static_cast<long long>(file_bytes)) +
                " (truncated, or the header lies about its counts)");
  }
  requireMemory(path + ": reading it",
                points * (double(header.point_step) + sizeof(pcl::PointXYZRGBA)));
}

}  // namespace

pcl::PointCloud<pcl::PointXYZRGBA> loadOrganizedPCD(const std::string& path) {
  requireReadableFile(path);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  checkPcdHeader(path, reader);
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
