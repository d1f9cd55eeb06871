#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace grabcut3d {

/// A pinhole camera in the OpenCV convention: camera x right, y down, z forward.
/// A world point p maps to c = world_to_camera * p and to the pixel
///   u = fx * c.x / c.z + cx,   v = fy * c.y / c.z + cy.
struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
  Eigen::Matrix4d world_to_camera = Eigen::Matrix4d::Identity();

  /// The point in camera coordinates.
  Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const;
  /// The pixel of a point in camera coordinates (meaningless for c.z <= 0).
  Eigen::Vector2d project(const Eigen::Vector3d& camera_point) const;
  /// The camera centre in world coordinates.
  Eigen::Vector3d centre() const;
  /// The world direction (unit length) of the ray from centre() through a pixel: the points
  /// centre() + t * direction, t > 0, are the points in front of the camera that project to it.
  Eigen::Vector3d pixelDirection(const Eigen::Vector2d& pixel) const;
};

/// Throws grabcut3d::Error with `where` (e.g. "box 0: ") before the first invalid field: image
/// size, focal lengths, principal point, a non-finite or singular world_to_camera (its last row
/// must be 0 0 0 1).
void validateCamera(const PinholeCamera& camera, const std::string& where);

/// A pixel rectangle [u_min, u_max] x [v_min, v_max], bounds included.
struct PixelRect {
  double u_min = 0, v_min = 0, u_max = 0, v_max = 0;

  bool contains(const Eigen::Vector2d& pixel) const {
    return pixel.x() >= u_min && pixel.x() <= u_max && pixel.y() >= v_min && pixel.y() <= v_max;
  }
};

/// One box drawn by the user: the camera it was drawn in, the rectangle, and an optional
/// depth range [near, far] in camera z. Its frustum is the set of points in front of the
/// camera (c.z > 0), inside the depth range when given, whose pixel lies in the rectangle.
struct BoxPrompt {
  PinholeCamera camera;
  PixelRect rect;
  std::optional<std::pair<double, double>> depth;

  bool contains(const Eigen::Vector3d& world_point) const;
};

/// Throws grabcut3d::Error naming the box (by index) and the field that is invalid: image size,
/// focal lengths, a non-finite or singular world_to_camera (its last row must be 0 0 0 1),
/// a rectangle that is inverted, empty or wholly outside the image, a depth range that is not
/// 0 <= near < far.
void validateBoxPrompt(const BoxPrompt& box, std::size_t index = 0);

/// Foreground mask of the paper's bounding volume: 1 for points inside every box's frustum.
/// An empty list of boxes throws, since it would make everything foreground by vacuity.
std::vector<std::uint8_t> insideAllFrusta(const std::vector<Eigen::Vector3d>& points,
                                          const std::vector<BoxPrompt>& boxes);

/// `rect` clipped to the image of `camera`: [0, width - 1] x [0, height - 1].
PixelRect clipToImage(PixelRect rect, const PinholeCamera& camera);

/// The bounding rectangle of the pixels of `points` (those in front of the camera) in
/// `camera`, enlarged by `margin` times its width (left and right) and height (top and
/// bottom), clipped to the image. Throws grabcut3d::Error when no point is in front.
BoxPrompt boxAroundPoints(const PinholeCamera& camera, const std::vector<Eigen::Vector3d>& points,
                          double margin);

/// The box of whole pixels [u_min, u_max] x [v_min, v_max] (an object's pixels in an organized
/// frame, bounds included) seen by `camera`, enlarged by `margin` times its size in pixels
/// (u_max - u_min + 1, v_max - v_min + 1) on each side, clipped to the image: the OSD suite's
/// box around an object's pixels.
BoxPrompt boxAroundPixels(const PinholeCamera& camera, int u_min, int v_min, int u_max, int v_max,
                          double margin);

}  // namespace grabcut3d
