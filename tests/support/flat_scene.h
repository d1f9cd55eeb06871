#pragma once

// The colour term's test scene, shared by the solver's tests and the mesh classes' tests.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/parameters.h"
#include "test_meshes.h"

namespace grabcut3d::testing {

const Eigen::Vector3f kRed(0.8f, 0.1f, 0.1f), kGreen(0.3f, 0.5f, 0.3f);

inline bool inSquare(const Eigen::Vector3d& p, double lo, double hi) {
  return p.x() > lo && p.x() < hi && p.y() > lo && p.y() < hi;
}

// A flat 30 x 30 grid: the initial foreground F is the faces of [5, 25]^2, a red patch
// [11, 19]^2 lies inside it, everything else is green. Geometry cannot tell the patch from the
// rest of F: only colour can.
struct FlatScene {
  std::shared_ptr<SurfaceGraph> graph;
  std::vector<std::uint8_t> foreground, red;
};

inline FlatScene flatScene() {
  FlatScene scene;
  const MeshArrays mesh = grid(30, 30);
  scene.graph = std::make_shared<SurfaceGraph>(buildFaceGraph(mesh));
  const auto centroids = faceCentroids(mesh);
  for (const Eigen::Vector3d& c : centroids) {
    scene.foreground.push_back(inSquare(c, 5, 25));
    scene.red.push_back(inSquare(c, 11, 19));
    scene.graph->colours.push_back(scene.red.back() ? kRed : kGreen);
  }
  return scene;
}

// The box of F seen from above: pixel (u, v) = world (x, y) in a 30 x 30 image.
inline BoxPrompt flatSceneBox() {
  BoxPrompt box;
  box.camera.width = box.camera.height = 30;
  box.camera.fx = box.camera.fy = 10.0;
  box.camera.cx = box.camera.cy = 15.0;
  box.camera.world_to_camera(0, 3) = -15.0;
  box.camera.world_to_camera(1, 3) = -15.0;
  box.camera.world_to_camera(2, 3) = 10.0;
  box.rect = {5.0, 5.0, 25.0, 25.0};
  return box;
}

inline Parameters flatSceneParameters(double colour_weight) {
  Parameters parameters;
  // A weak smoothness: at the default the cheapest cut of a flat patch is no object at all.
  parameters.energy.gamma = 10.0;
  parameters.colour.weight = colour_weight;
  return parameters;
}

}  // namespace grabcut3d::testing
