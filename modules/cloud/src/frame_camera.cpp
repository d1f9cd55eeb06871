#include "grabcut3d/cloud/frame_camera.h"

#include <algorithm>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

PinholeCamera kinectCamera(int width, int height) {
  if (width < 1 || height < 1 || width > 65535 || height > 65535)
    throw Error("camera: image size " + std::to_string(width) + " x " + std::to_string(height) +
                " is outside [1, 65535]");
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 525.0 * width / 640.0;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  return camera;
}

BoxPrompt pixelBox(const PinholeCamera& camera, const PixelRect& rect) {
  BoxPrompt box;
  box.camera = camera;
  box.rect = rect;
  validateBoxPrompt(box);
  return box;
}

BoxPrompt clippedPixelBox(const PinholeCamera& camera, const PixelRect& rect) {
  validateBoxPrompt({camera, rect, std::nullopt});
  const PixelRect clipped{std::max(0.0, rect.u_min), std::max(0.0, rect.v_min),
                          std::min(double(camera.width - 1), rect.u_max),
                          std::min(double(camera.height - 1), rect.v_max)};
  return pixelBox(camera, clipped);
}

}  // namespace grabcut3d
