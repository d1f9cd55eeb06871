#include "grabcut3d/viewer/vtk_camera.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkTransform.h>
#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

Eigen::Matrix4d toEigen(vtkMatrix4x4* matrix) {
  Eigen::Matrix4d result;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) result(r, c) = matrix->GetElement(r, c);
  return result;
}

std::string sizeText(int width, int height) {
  return std::to_string(width) + " x " + std::to_string(height);
}

}  // namespace

Eigen::Vector2d pixelFromDisplay(double x, double y, int height) {
  return {x - 0.5, height - 0.5 - y};
}

Eigen::Vector2d displayFromPixel(const Eigen::Vector2d& pixel, int height) {
  return {pixel.x() + 0.5, height - 0.5 - pixel.y()};
}

PixelRect rectFromEventPositions(int x0, int y0, int x1, int y1, int height) {
  PixelRect rect;
  rect.u_min = std::min(x0, x1);
  rect.u_max = std::max(x0, x1);
  rect.v_min = height - 1 - std::max(y0, y1);
  rect.v_max = height - 1 - std::min(y0, y1);
  return rect;
}

PinholeCamera pinholeFromVtkCamera(vtkCamera* camera, int width, int height) {
  if (!camera) throw Error("VTK camera: no camera given");
  if (width <= 0 || height <= 0) {
    throw Error("VTK camera: the window size " + sizeText(width, height) + " is not positive");
  }
  if (camera->GetParallelProjection()) {
    throw Error("VTK camera: a parallel projection is not a pinhole camera");
  }
  const double aspect = static_cast<double>(width) / height;
  Eigen::Matrix4d projection = toEigen(camera->GetProjectionTransformMatrix(aspect, -1.0, 1.0));
  if (!(projection(3, 2) < 0.0)) {
    throw Error("VTK camera: the projection does not divide by the depth (not a pinhole camera)");
  }
  projection /= -projection(3, 2);
  const double tolerance = 1e-9 * projection.cwiseAbs().maxCoeff();
  for (const auto& [r, c] : {std::pair{0, 1}, {1, 0}, {2, 0}, {2, 1}, {3, 0}, {3, 1}, {3, 3}}) {
    if (std::abs(projection(r, c)) > tolerance) {
      throw Error("VTK camera: the projection is sheared or off-axis (not a pinhole camera)");
    }
  }
  PinholeCamera pinhole;
  pinhole.width = width;
  pinhole.height = height;
  pinhole.fx = 0.5 * width * projection(0, 0);
  pinhole.fy = 0.5 * height * projection(1, 1);
  pinhole.cx = 0.5 * width * (1.0 - projection(0, 2)) - 0.5;
  pinhole.cy = 0.5 * height * (1.0 + projection(1, 2)) - 0.5;
  if (!(pinhole.fx > 0.0) || !(pinhole.fy > 0.0)) {
    throw Error("VTK camera: the projection mirrors the image (not a pinhole camera)");
  }
  // VTK's camera looks down -z with y up; the OpenCV camera looks down +z with y down.
  const Eigen::Matrix4d flip = Eigen::Vector4d(1.0, -1.0, -1.0, 1.0).asDiagonal();
  pinhole.world_to_camera = flip * toEigen(camera->GetViewTransformMatrix());
  pinhole.world_to_camera.row(3) << 0.0, 0.0, 0.0, 1.0;
  return pinhole;
}

BoxPrompt boxPromptFromVtkCamera(vtkCamera* camera, int width, int height, const PixelRect& rect) {
  BoxPrompt box;
  box.camera = pinholeFromVtkCamera(camera, width, height);
  box.rect = rect;
  return box;
}

void applyPinholeToVtkCamera(const PinholeCamera& pinhole, vtkCamera* camera,
                             double focal_distance) {
  if (!camera) throw Error("VTK camera: no camera given");
  if (!(focal_distance > 0.0)) throw Error("VTK camera: the focal distance must be positive");
  if (pinhole.width <= 0 || pinhole.height <= 0 || !(pinhole.fx > 0.0) || !(pinhole.fy > 0.0)) {
    throw Error("VTK camera: the pinhole camera needs a positive image size and focal lengths");
  }
  const Eigen::Matrix3d rotation = pinhole.world_to_camera.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = pinhole.world_to_camera.topRightCorner<3, 1>();
  if (!rotation.allFinite() || !translation.allFinite() ||
      (rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      rotation.determinant() <= 0.0) {
    throw Error(
        "VTK camera: world_to_camera is not a rotation and translation (VTK cameras are rigid)");
  }
  const Eigen::Vector3d centre = -rotation.transpose() * translation;
  const Eigen::Vector3d forward = rotation.row(2).transpose();
  const Eigen::Vector3d up = -rotation.row(1).transpose();
  const Eigen::Vector3d focal_point = centre + focal_distance * forward;

  camera->SetParallelProjection(false);
  camera->SetUseHorizontalViewAngle(false);
  camera->SetPosition(centre.data());
  camera->SetFocalPoint(focal_point.data());
  camera->SetViewUp(up.data());
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  camera->SetViewAngle(2.0 * std::atan(0.5 * pinhole.height / pinhole.fy) * kDegrees);
  // The principal point lands at normalised device coordinates (target_x, target_y); VTK puts
  // the optical axis at -WindowCenter, and the x scale below multiplies the x shift too.
  const double scale_x = pinhole.fx / pinhole.fy;
  const double target_x = 2.0 * (pinhole.cx + 0.5) / pinhole.width - 1.0;
  const double target_y = 1.0 - 2.0 * (pinhole.cy + 0.5) / pinhole.height;
  camera->SetWindowCenter(-target_x / scale_x, -target_y);
  if (scale_x == 1.0) {
    camera->SetUserTransform(nullptr);
  } else {
    vtkNew<vtkTransform> stretch;  // applied after the projection, in device coordinates
    stretch->Scale(scale_x, 1.0, 1.0);
    camera->SetUserTransform(stretch);
  }
}

}  // namespace grabcut3d
