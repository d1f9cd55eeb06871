// What the benches share: the OSD frames of a folder (frames, clouds) and the median (also
// normal-filter).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d::bench {

/// The .pcd files of `folder` in name order, the first `max_frames` of them when > 0. Throws
/// Error naming the folder when it does not exist or holds none.
inline std::vector<std::string> pcdFiles(const std::string& folder, int max_frames) {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(folder)) throw Error(folder + ": no such folder");
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".pcd") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(folder + ": no .pcd file");
  if (max_frames > 0 && files.size() > std::size_t(max_frames)) files.resize(max_frames);
  return files;
}

/// The median (the mean of the middle two for an even count); 0 for none.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace grabcut3d::bench
