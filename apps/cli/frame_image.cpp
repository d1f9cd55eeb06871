#include "frame_image.h"

#include <algorithm>
#include <cmath>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/viewer/scene_view.h"
#include "rgb_image.h"

namespace grabcut3d::cli {

void writeFrameImage(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& frame,
                     const std::vector<std::uint8_t>& object, const PixelRect& box) {
  const int width = int(frame.width), height = int(frame.height);
  if (object.size() != frame.size())
    throw Error(path + ": " + std::to_string(object.size()) + " labels for a frame of " +
                std::to_string(frame.size()) + " pixels");
  // A depth-only camera's frames are black: shade them by depth instead.
  const apps::Rgb no_depth{30, 30, 30};
  apps::RgbImage image = apps::hasColour(frame) ? apps::frameImage(frame, 1.0, no_depth)
                                                : apps::depthImage(frame, no_depth);
  apps::markPixels(image, object, kObjectColour, 2, 3);
  // The box, two pixels wide, clipped to the image.
  const int u0 = std::clamp(int(std::lround(box.u_min)), 0, width - 1);
  const int u1 = std::clamp(int(std::lround(box.u_max)), 0, width - 1);
  const int v0 = std::clamp(int(std::lround(box.v_min)), 0, height - 1);
  const int v1 = std::clamp(int(std::lround(box.v_max)), 0, height - 1);
  apps::outlineRect(image, u0, v0, u1, v1, kBoxColours[0], 2);
  image.writePNG(path);
}

}  // namespace grabcut3d::cli
