#include "grabcut3d/algorithm/box_prompt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

Eigen::Vector3d PinholeCamera::toCamera(const Eigen::Vector3d& world) const {
  return world_to_camera.topLeftCorner<3, 3>() * world + world_to_camera.topRightCorner<3, 1>();
}

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& c) const {
  return {fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy};
}

Eigen::Vector3d PinholeCamera::centre() const {
  const Eigen::Matrix3d rotation = world_to_camera.topLeftCorner<3, 3>();
  return -rotation.inverse() * world_to_camera.topRightCorner<3, 1>();
}

Eigen::Vector3d PinholeCamera::pixelDirection(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d in_camera((pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0);
  const Eigen::Matrix3d rotation = world_to_camera.topLeftCorner<3, 3>();
  return (rotation.inverse() * in_camera).normalized();
}

bool BoxPrompt::contains(const Eigen::Vector3d& world_point) const {
  const Eigen::Vector3d c = camera.toCamera(world_point);
  if (!(c.z() > 0.0)) return false;
  if (depth && (c.z() < depth->first || c.z() > depth->second)) return false;
  return rect.contains(camera.project(c));
}

void validateCamera(const PinholeCamera& camera, const std::string& where) {
  if (camera.width <= 0 || camera.height <= 0) {
    throw Error(where + "camera width and height must be positive, got " +
                std::to_string(camera.width) + " x " + std::to_string(camera.height));
  }
  if (!(std::isfinite(camera.fx) && camera.fx > 0.0 && std::isfinite(camera.fy) &&
        camera.fy > 0.0)) {
    throw Error(where + "camera fx and fy must be finite and positive, got fx = " +
                std::to_string(camera.fx) + ", fy = " + std::to_string(camera.fy));
  }
  if (!(std::isfinite(camera.cx) && std::isfinite(camera.cy))) {
    throw Error(where + "camera cx and cy must be finite");
  }
  if (!camera.world_to_camera.allFinite()) {
    throw Error(where + "world_to_camera has a non-finite entry");
  }
  if (camera.world_to_camera.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw Error(where + "world_to_camera's last row must be [0, 0, 0, 1]");
  }
  const double determinant = camera.world_to_camera.topLeftCorner<3, 3>().determinant();
  if (!(std::abs(determinant) > 1e-12)) {
    throw Error(where + "world_to_camera is singular (its 3x3 part has determinant " +
                std::to_string(determinant) + ")");
  }
}

void validateBoxPrompt(const BoxPrompt& box, std::size_t index) {
  const std::string where = "box " + std::to_string(index) + ": ";
  const PinholeCamera& camera = box.camera;
  validateCamera(camera, where);
  const PixelRect& r = box.rect;
  if (!(std::isfinite(r.u_min) && std::isfinite(r.u_max) && std::isfinite(r.v_min) &&
        std::isfinite(r.v_max))) {
    throw Error(where + "rect has a non-finite bound");
  }
  if (!(r.u_min < r.u_max && r.v_min < r.v_max)) {
    throw Error(where + "rect [u_min, v_min, u_max, v_max] must have u_min < u_max and v_min < " +
                "v_max (inverted or zero-size rectangle)");
  }
  if (r.u_max < 0 || r.v_max < 0 || r.u_min > camera.width || r.v_min > camera.height) {
    throw Error(where + "rect lies wholly outside the " + std::to_string(camera.width) + " x " +
                std::to_string(camera.height) + " image");
  }
  if (box.depth) {
    const auto [near, far] = *box.depth;
    if (!(std::isfinite(near) && std::isfinite(far) && near >= 0.0 && near < far)) {
      throw Error(where + "depth [near, far] must satisfy 0 <= near < far, got [" +
                  std::to_string(near) + ", " + std::to_string(far) + "]");
    }
  }
}

std::vector<std::uint8_t> insideAllFrusta(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<BoxPrompt>& boxes) {
  if (boxes.empty()) throw Error("no box given: at least one box prompt is needed");
  for (std::size_t b = 0; b < boxes.size(); ++b) validateBoxPrompt(boxes[b], b);
  std::vector<std::uint8_t> inside(points.size(), 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (const BoxPrompt& box : boxes) {
      if (!box.contains(points[i])) {
        inside[i] = 0;
        break;
      }
    }
  }
  return inside;
}

PixelRect clipToImage(PixelRect rect, const PinholeCamera& camera) {
  rect.u_min = std::max(rect.u_min, 0.0);
  rect.v_min = std::max(rect.v_min, 0.0);
  rect.u_max = std::min(rect.u_max, camera.width - 1.0);
  rect.v_max = std::min(rect.v_max, camera.height - 1.0);
  return rect;
}

BoxPrompt boxAroundPoints(const PinholeCamera& camera, const std::vector<Eigen::Vector3d>& points,
                          double margin) {
  const double inf = std::numeric_limits<double>::infinity();
  PixelRect rect{inf, inf, -inf, -inf};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d c = camera.toCamera(p);
    if (!(c.z() > 0)) continue;
    const Eigen::Vector2d uv = camera.project(c);
    rect.u_min = std::min(rect.u_min, uv.x()), rect.u_max = std::max(rect.u_max, uv.x());
    rect.v_min = std::min(rect.v_min, uv.y()), rect.v_max = std::max(rect.v_max, uv.y());
  }
  if (rect.u_min > rect.u_max) throw Error("box around points: no point is in front of the camera");
  const double w = rect.u_max - rect.u_min, h = rect.v_max - rect.v_min;
  rect.u_min -= margin * w, rect.u_max += margin * w;
  rect.v_min -= margin * h, rect.v_max += margin * h;
  BoxPrompt box;
  box.camera = camera;
  box.rect = clipToImage(rect, camera);
  return box;
}

BoxPrompt boxAroundPixels(const PinholeCamera& camera, int u_min, int v_min, int u_max, int v_max,
                          double margin) {
  const double w = u_max - u_min + 1, h = v_max - v_min + 1;
  BoxPrompt box;
  box.camera = camera;
  box.rect = clipToImage(
      {u_min - margin * w, v_min - margin * h, u_max + margin * w, v_max + margin * h}, camera);
  return box;
}

}  // namespace grabcut3d
