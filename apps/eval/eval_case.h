#pragma once

// The data grabcut3d_eval works on: scenes, the cases (one object or part, one prompt) cut from
// them, and what a method predicts.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d::eval {

/// One scene (a generated scene, an OSD frame, a PSB model) as every method sees it.
struct Scene {
  std::string name;
  std::string split;  ///< "learn" or "test"
  MeshArrays mesh;
  std::shared_ptr<const SurfaceGraph> graph;  ///< the face graph of mesh
  std::vector<Eigen::Vector3d> points;        ///< the mesh vertices
  std::vector<std::uint8_t> valid_points;     ///< 0 for OSD's NaN pixels (stored as 0, 0, 0)
  /// OSD: the organized 640 x 480 cloud, point i = vertex i = pixel i (NaN where invalid).
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr organized;
  /// Scoring elements: true = points (vertices; OSD), false = faces (synthetic, PSB).
  bool score_points = false;
  /// Length unit of the scene for the peers' size parameters: 1 for scenes in metres (OSD,
  /// synthetic), the bounding-box diagonal for PSB models.
  double scale = 1.0;
};

/// One extraction to score: a scene, an object in it and the prompt.
struct Case {
  std::shared_ptr<const Scene> scene;
  std::string object;                ///< object or part id
  std::vector<BoxPrompt> box;        ///< the protocol's box (one)
  std::vector<BoxPrompt> two_views;  ///< the box and a second view's (empty: not applicable)
  std::vector<BoxPrompt> depth;      ///< the box limited in depth (empty: not applicable)
  std::vector<BoxPrompt> tight;      ///< the box without enlargement (empty: not applicable)
  std::vector<std::uint8_t> truth;   ///< per scoring element
};

/// A method's answer: a face mask, or a vertex mask (the other one left empty).
struct Prediction {
  std::vector<std::uint8_t> faces;
  std::vector<std::uint8_t> points;
};

using Method = std::function<Prediction(const Scene&, const std::vector<BoxPrompt>&)>;

}  // namespace grabcut3d::eval
