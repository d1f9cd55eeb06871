#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>
#include <Eigen/Core>

#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// How a point cloud becomes a SurfaceGraph.
struct CloudGraphOptions {
  /// Neighbours per point of the kNN graph (pcl::search::KdTree, FLANN). The graph is the
  /// symmetric closure: i and j are linked when either is among the other's k nearest (about
  /// 1.3 k links per point). Why 6: the smoothness weight gamma is the mesh's, and each link
  /// adds gamma exp(-D / sigma_v) to a cut, so more links make the same boundary dearer. At
  /// k = 10 the weak creases of generated objects (capsules and cylinders sunk into the floor)
  /// stay uncut and the object is lost; k = 4 cuts noisy Kinect frames apart (OSD mean IoU
  /// 0.80 against 0.85 at k = 6; tests/cloud).
  int k = 6;
  /// > 0: a radius graph instead (every pair closer than `radius`, cloud units), symmetric by
  /// construction; `k` is then unused.
  double radius = 0.0;
  /// Neighbourhood of pcl::NormalEstimation when normals are estimated on an unorganized cloud
  /// (and for the points an organized estimate leaves undefined). Small enough not to blur
  /// creases and thin walls: 20 lost the generated cylinder and half the cup, 10 gives them.
  int normal_k = 10;
  /// Organized clouds: pcl::IntegralImageNormalEstimation (COVARIANCE_MATRIX) with this
  /// smoothing size in pixels and maximum depth change factor (PCL's parameters).
  bool integral_image_normals = true;
  float normal_smoothing_size = 10.0f;
  float max_depth_change_factor = 0.02f;
  /// Estimated normals are turned towards this point (LCCP's convention: normals towards the
  /// sensor, which on a depth frame is outwards). Unset: the cloud's sensor_origin_. Normals
  /// taken from the cloud are used as they are; they must point outwards, as for meshes.
  std::optional<Eigen::Vector3d> viewpoint;
};

/// A cloud's neighbour graph and the mapping between graph nodes and cloud points. Points that
/// are not finite (the NaN pixels of organized clouds) and points outside the given indices
/// are no nodes; the mapping keeps every node tied to its point's index in the cloud.
///   graph.positions  the point coordinates
///   graph.normals    unit normals (from the cloud, else estimated); zero where undefined,
///                    which the edge weights treat as flat (no crease evidence)
///   graph.areas      the surface a point stands for: the square of its mean link length
///                    (proportional to 1 / sampling density). Neither the data term nor the
///                    normalisers read it: the normalisers are means over links and the data
///                    term is a path length; only the component filter's area fallback does.
///   graph.geodesic   the point distance (d_delta of the link)
///   graph.colours    the points' RGB for point types with rgb / rgba (PointXYZRGB(A),
///                    PointXYZRGBNormal...), empty otherwise: the colour term's input
/// Convexity is left to the core's edge weights (isConvexLink: (n_i - n_j).(x_i - x_j) > 0,
/// LCCP's local convexity criterion), fed with the normals above; the graph stores none.
struct CloudGraph {
  SurfaceGraph graph;
  std::vector<std::int32_t> point_of_node;  ///< node k is cloud point point_of_node[k]
  std::vector<std::int32_t> node_of_point;  ///< per cloud point: its node, -1 when skipped
  std::int64_t estimated_normals = 0;       ///< normals estimated (0 when the cloud had them)
  std::int64_t undefined_normals = 0;       ///< nodes left with a zero normal
};

/// Builds the neighbour graph of `cloud` (positions) with optional per-point `normals` (same
/// size as the cloud; nullptr: estimated) over `indices` (nullptr: every point). Throws
/// grabcut3d::Error when fewer than two points are usable, the normals do not match the cloud,
/// an index is outside the cloud, or an option is out of range.
CloudGraph buildCloudGraph(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                           const pcl::PointCloud<pcl::Normal>* normals, const pcl::Indices* indices,
                           const CloudGraphOptions& options = {});

/// The same for any point type with x, y, z: its normals are used when the type has
/// normal_x/y/z fields (PointNormal, PointXYZRGBNormal...), estimated otherwise.
template <typename PointT>
CloudGraph buildCloudGraph(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices,
                           const CloudGraphOptions& options = {});

}  // namespace grabcut3d

#include "grabcut3d/cloud/impl/cloud_graph.hpp"
