#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "grabcut3d/algorithm/box_prompt.h"

namespace grabcut3d::cli {

/// Writes the colour image of an organized frame (shaded by depth when it has no colour) as a
/// PNG (width x height, atomically): the
/// object's pixels (`object`, one entry per pixel) blended with the viewer's object orange,
/// pixels without depth dark, the box outlined in the viewer's box-1 colour. Throws Error
/// naming the path when it cannot be written.
void writeFrameImage(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& frame,
                     const std::vector<std::uint8_t>& object, const PixelRect& box);

}  // namespace grabcut3d::cli
