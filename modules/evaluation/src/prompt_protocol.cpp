#include "grabcut3d/evaluation/prompt_protocol.h"

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

PinholeCamera lookAtCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                           const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = target - eye;
  if (forward.norm() <= 0) throw Error("look-at camera: the eye is at the target");
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d down = -up + up.dot(z) * z;  // -up, made orthogonal to z
  if (down.norm() < 1e-9) {
    // Looking along `up`: any perpendicular will do.
    down = z.unitOrthogonal();
  }
  const Eigen::Vector3d y = down.normalized();
  const Eigen::Vector3d x = y.cross(z);
  PinholeCamera camera;
  Eigen::Matrix3d rotation;
  rotation.row(0) = x.transpose();
  rotation.row(1) = y.transpose();
  rotation.row(2) = z.transpose();
  camera.world_to_camera.setIdentity();
  camera.world_to_camera.topLeftCorner<3, 3>() = rotation;
  camera.world_to_camera.topRightCorner<3, 1>() = -rotation * eye;
  return camera;
}

namespace {

PixelRect clipToImage(PixelRect rect, const PinholeCamera& camera) {
  rect.u_min = std::max(rect.u_min, 0.0);
  rect.v_min = std::max(rect.v_min, 0.0);
  rect.u_max = std::min(rect.u_max, camera.width - 1.0);
  rect.v_max = std::min(rect.v_max, camera.height - 1.0);
  return rect;
}

}  // namespace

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

BoxPrompt jitterBox(const BoxPrompt& box, double du, double dv, double scale) {
  const PixelRect& r = box.rect;
  const double w = r.u_max - r.u_min, h = r.v_max - r.v_min;
  const double cu = 0.5 * (r.u_min + r.u_max) + du * w, cv = 0.5 * (r.v_min + r.v_max) + dv * h;
  BoxPrompt out = box;
  out.rect = clipToImage(
      {cu - 0.5 * scale * w, cv - 0.5 * scale * h, cu + 0.5 * scale * w, cv + 0.5 * scale * h},
      box.camera);
  return out;
}

std::vector<Jitter> jitterSet() {
  return {{0.1, 0, 1},        {-0.1, 0, 1},       {0, 0.1, 1},       {0, -0.1, 1},
          {0, 0, 0.9},        {0, 0, 1.1},        {0.07, 0.07, 0.9}, {-0.07, 0.07, 1.1},
          {0.07, -0.07, 1.1}, {-0.07, -0.07, 0.9}};
}

}  // namespace grabcut3d
