#include "grabcut3d/evaluation/prompt_protocol.h"

#include <algorithm>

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
