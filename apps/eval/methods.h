#pragma once

// The methods compared, all behind the same signature: a scene and the boxes in, a mask out.

#include "eval_case.h"
#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d::eval {

/// Every face whose centroid is inside all the boxes' frusta.
Method boxOnly();

/// Ours (GrabCutSolver on the scene's face graph).
Method grabcut3dMethod(const Parameters& parameters);

/// The vertices inside all frusta (valid ones only): the region the point-based peers see.
std::vector<std::int32_t> boxRegion(const Scene& scene, const std::vector<BoxPrompt>& boxes);

/// pcl::MinCutSegmentation on the box region's points, expressed in the first box's camera
/// frame (PCL's unary term uses the x-y distance to the foreground point: the image plane).
/// Foreground point: the centroid of the region's points. Radius: radius_factor times half the
/// larger side of the rectangle back-projected at the centroid's depth.
struct MinCutOptions {
  double radius_factor = 1.0;
  double sigma = 0.005;  ///< times Scene::scale
  int neighbours = 14;
  double source_weight = 0.8;
};
Method pclMinCut(const MinCutOptions& options);

/// pcl::GrabCut<PointXYZRGBA> on the organized cloud with the rectangle's pixels as the
/// unknown region (everything else background), at most max_iterations refinements. With
/// textbook_beta the neighbour links use beta = 1 / (2 <|z_m - z_n|^2>) instead of PCL 1.13's
/// 1e5 times that. Scenes without an organized cloud give an empty prediction.
struct GrabCutOptions {
  bool textbook_beta = false;
  int max_iterations = 10;
};
Method pclGrabCut(const GrabCutOptions& options);

/// pcl::SupervoxelClustering + pcl::LCCPSegmentation on the points inside the rectangle
/// enlarged by `margin` on each side (first box's frame). The object: the segments with more
/// than half their points inside the box (all frusta) and no point in the outer half of the
/// margin ring (those run on beyond the region: support, neighbours).
struct LccpOptions {
  double margin = 0.15;
  double voxel = 0.0075;              ///< times Scene::scale
  double seed = 0.03;                 ///< times Scene::scale
  double concavity_tolerance = 10.0;  ///< degrees
  double smoothness = 0.1;
  bool sanity_criterion = true;
  int k_factor = 0;
};
Method pclLccp(const LccpOptions& options);

}  // namespace grabcut3d::eval
