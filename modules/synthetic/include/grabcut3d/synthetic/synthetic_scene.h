#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d {

/// What to generate. Every field is checked by generateSyntheticScene, which throws
/// grabcut3d::Error naming the field that is out of range.
struct SyntheticSceneSpec {
  /// Wanted number of triangles, in [4000, 20000000]. The result is typically within 7% of
  /// it (about 1% above 100k faces).
  std::int64_t target_faces = 50000;
  /// Objects on the support, in [1, 8].
  int num_objects = 4;
  /// Standard deviation of the vertex displacement along the vertex normal, in voxels, in
  /// [0, 2]. Labels and geometry of the primitives are those of the noise-free surface.
  double noise = 0.0;
  /// A back wall standing on the far (+y) edge of the floor slab, meeting it in a concave
  /// crease.
  bool back_wall = true;
  /// Seed of the std::mt19937 that draws shapes, sizes, placement, view directions and noise.
  std::uint32_t seed = 1;
  /// Enlargement of the loose box on each side, as a fraction of the tight box's width
  /// (left, right) and height (top, bottom), in [0, 1]. The "no other object wholly inside
  /// the loose box" property is built for margins up to 0.5; beyond, it is best effort.
  double box_margin = 0.15;
};

/// One object of the scene and the prompts a user would draw around it.
struct SyntheticObject {
  int label = 0;      ///< 1..num_objects, the value of its faces in SyntheticScene::face_labels
  std::string shape;  ///< "box", "cylinder", "sphere", "cup" or "capsule"
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centre of the primitive (world)
  double radius = 0.0;  ///< radius about centre of a sphere holding the object's surface
  /// The camera looks at centre from above and in front, its box is the bounding rectangle of
  /// the projected centroids of ALL the object's faces (back-facing ones included), enlarged
  /// by box_margin on each side: it holds every face of the object, parts of the support
  /// and usually of neighbours, but no other object wholly.
  BoxPrompt loose_box;
  /// Same camera, enlargement 0: the tightest box holding every face of the object (centroids
  /// computed as buildFaceGraph computes them, so the containment is exact).
  BoxPrompt tight_box;
};

/// A generated table-top scene, in metres: +z is up, the floor slab's top is the plane z = 0,
/// the objects stand on it around the origin, the back wall (if any) runs along the far +y
/// edge. The mesh is one closed, consistently oriented triangle mesh (outward normals, one
/// connected component, no boundary or non-manifold edges) extracted by marching cubes
/// (vtkFlyingEdges3D) from the signed distance field of the union of all solids, so every
/// object meets the support in a sharp concave crease.
struct SyntheticScene {
  MeshArrays mesh;
  /// Per face: 0 for the support (slab and wall), k for object k: the solid with the smallest
  /// signed distance at the (noise-free) face centroid, ties to the support. Exception: marching
  /// cubes cuts each crease with a chamfer about one voxel wide, which that rule would split
  /// down the middle between coplanar faces; a face within 1.5 voxels of both an object and
  /// the support goes instead to the solid whose surface normal its own normal is closer to
  /// (ties to the support), so the label boundary follows a concave fold of the chamfer.
  std::vector<std::int32_t> face_labels;
  std::vector<SyntheticObject> objects;  ///< objects[k - 1] has label k
  double voxel_size = 0.0;               ///< marching-cubes grid spacing (metres)
};

/// Builds the scene of a spec; the same spec (seed included) gives the identical mesh, labels
/// and prompts. Scene: a floor slab of about 0.6-1 m (3 cm thick, more at coarse resolution),
/// optionally a back wall as tall as the objects plus 5 cm, and num_objects objects of 5-15 cm
/// (boxes rotated about the vertical, cylinders, spheres and horizontal capsules sunk by 15-25%
/// of their radius into the slab, cups open at the top), standing apart by gaps of 0.2-0.45 of
/// an object's footprint to a neighbour. The first five objects have five different shapes.
/// The voxel size is calibrated on face-counting runs so that the face count comes close to
/// target_faces.
///
/// Cameras: 640 x 480, fx = fy = 525, cx = 319.5, cy = 239.5 (OpenCV convention), looking at
/// the object's centre from 30-45 degrees of elevation on the front (-y) side, at a distance
/// where the object spans about a third of the image height. Each object has its own azimuth
/// (drawn within 35 degrees of straight ahead), moved in steps of 15 degrees, up to 75 degrees
/// from straight ahead, when needed so that the loose box swallows no other object and the
/// object is mostly unoccluded; placement moves objects until such a view exists for every
/// object.
///
/// Cost, measured once (Release, /usr/bin/time -v, 4 objects and the back wall, on a shared
/// 2-core machine; vtkFlyingEdges3D runs on VTK's TBB back-end):
///      100k faces:  0.13 s wall, peak RSS  28 MB
///        1M faces:  0.66 s wall, peak RSS  98 MB
///       10M faces:  6.1  s wall, peak RSS 356 MB
///       20M faces: 15.9  s wall, peak RSS 706 MB
/// The field is sampled in slabs of at most 8M voxels along y, stitched exactly on their
/// shared planes, so the peak is the output itself (about 35 bytes per face: the mesh, the
/// labels and the per-object centroid lists used for the boxes).
SyntheticScene generateSyntheticScene(const SyntheticSceneSpec& spec);

}  // namespace grabcut3d
