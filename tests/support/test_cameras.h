#pragma once

// Cameras and clicks of the click tests, shared by the algorithm's and the mesh module's tests.

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "test_meshes.h"

namespace grabcut3d::testing {

// A camera at (cx, cy, height) looking straight down (-z): world x right, world y up the image.
inline PinholeCamera topCamera(double x, double y, double height) {
  PinholeCamera camera;
  camera.world_to_camera << 1, 0, 0, -x, 0, -1, 0, y, 0, 0, -1, height, 0, 0, 0, 1;
  return camera;
}

inline Click clickAt(const PinholeCamera& camera, const Eigen::Vector3d& world, bool object) {
  Click click;
  click.camera = camera;
  click.pixel = camera.project(camera.toCamera(world));
  click.object = object;
  return click;
}

// Two copies of a 10 x 10 grid: the first at z = 0, the second at z = 1 (nearer a camera above).
inline MeshArrays stackedGrids() {
  return withMovedCopy(grid(10, 10), Eigen::Vector3f(0, 0, 1));
}

}  // namespace grabcut3d::testing
