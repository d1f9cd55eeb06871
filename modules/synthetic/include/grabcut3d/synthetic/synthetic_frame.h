#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/synthetic/synthetic_scene.h"

namespace grabcut3d {

/// One depth-camera frame of a generated scene, as a Kinect-class sensor records it: depth in
/// whole millimetres (OpenNI's depth unit), 0 where no surface is seen. Pixel (u, v) is entry
/// v * width + u of every array.
struct SyntheticFrame {
  PinholeCamera camera;                          ///< the view (intrinsics and world_to_camera)
  std::vector<std::uint16_t> depth_mm;           ///< camera z, millimetres; 0: no return
  std::vector<std::array<std::uint8_t, 3>> rgb;  ///< colour: the surface's, shaded
  std::vector<std::int32_t> labels;  ///< the seen face's label (0 support, k object k); -1 none
};

/// Renders `scene` through `camera` (z-buffer over the scene's faces, pixel centres at integer
/// (u, v)) with depth noise of standard deviation noise * 1.425e-3 * z^2 metres (Khoshelham and
/// Elberink's model of the Kinect v1; noise = 0 is exact), then rounded to the millimetre.
/// Depths beyond 65.535 m are no return. Colours: a grey support, one hue per object, Lambert
/// shading towards the camera. Deterministic for a given seed. Throws grabcut3d::Error when
/// noise is negative or not finite.
SyntheticFrame renderSyntheticFrame(const SyntheticScene& scene, const PinholeCamera& camera,
                                    double noise = 1.0, std::uint32_t seed = 1);

/// The frame as the organized cloud a driver gives: width x height points in the camera's own
/// coordinates (x right, y down, z forward, metres), NaN where the depth is 0, with the colours.
pcl::PointCloud<pcl::PointXYZRGBA> syntheticFrameCloud(const SyntheticFrame& frame);

/// `camera` moved along a circle about the vertical (world +z) axis through `centre` by `angle`
/// radians, still looking the same way relative to the circle: a hand-held sweep around an
/// object.
PinholeCamera orbitCamera(const PinholeCamera& camera, const Eigen::Vector3d& centre, double angle);

}  // namespace grabcut3d
