#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/synthetic/synthetic_scene.h"

namespace grabcut3d {
namespace {

SyntheticSceneSpec makeSpec(std::int64_t faces, int objects = 4, std::uint32_t seed = 1) {
  SyntheticSceneSpec spec;
  spec.target_faces = faces;
  spec.num_objects = objects;
  spec.seed = seed;
  return spec;
}

// A generated scene with its face graph, shared by the tests that only read it.
struct Generated {
  SyntheticScene scene;
  SurfaceGraph graph;
  MeshTopologyReport report;
};

Generated generate(const SyntheticSceneSpec& spec) {
  Generated g;
  g.scene = generateSyntheticScene(spec);
  g.graph = buildFaceGraph(g.scene.mesh, &g.report);
  return g;
}

const Generated& standardScene() {
  static const Generated scene = generate(makeSpec(60000));
  return scene;
}

// Signed volume enclosed by a closed triangle mesh: positive for outward-facing triangles.
double enclosedVolume(const MeshArrays& mesh) {
  double volume = 0.0;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    const std::int64_t k = mesh.face_offsets[f];
    const Eigen::Vector3d a = mesh.points[mesh.face_vertices[k]].cast<double>();
    const Eigen::Vector3d b = mesh.points[mesh.face_vertices[k + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.points[mesh.face_vertices[k + 2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

void expectClosedSingleComponent(const Generated& g) {
  EXPECT_EQ(g.report.components, 1);
  EXPECT_EQ(g.report.boundary_edges, 0);
  EXPECT_EQ(g.report.nonmanifold_edges, 0);
  EXPECT_EQ(g.report.orientation_conflicts, 0);
  EXPECT_EQ(g.report.flipped_faces, 0) << "triangles are not wound consistently";
  EXPECT_GT(enclosedVolume(g.scene.mesh), 0.0) << "normals point inwards";
  // Every face is a triangle.
  for (std::int32_t f = 0; f < g.scene.mesh.numFaces(); ++f) {
    ASSERT_EQ(g.scene.mesh.face_offsets[f + 1] - g.scene.mesh.face_offsets[f], 3);
  }
}

TEST(SyntheticScene, FaceCountIsNearTheTarget) {
  for (std::int64_t target : {5000, 20000, 80000}) {
    const SyntheticScene scene = generateSyntheticScene(makeSpec(target));
    const double ratio = static_cast<double>(scene.mesh.numFaces()) / target;
    EXPECT_GT(ratio, 0.75) << "target " << target << ": " << scene.mesh.numFaces() << " faces";
    EXPECT_LT(ratio, 1.25) << "target " << target << ": " << scene.mesh.numFaces() << " faces";
    EXPECT_GT(scene.voxel_size, 0.0);
  }
}

TEST(SyntheticScene, FinerTargetsGiveSmallerVoxels) {
  const SyntheticScene coarse = generateSyntheticScene(makeSpec(10000));
  const SyntheticScene fine = generateSyntheticScene(makeSpec(40000));
  // Faces scale with 1 / voxel^2: four times the faces, about half the voxel.
  EXPECT_NEAR(fine.voxel_size / coarse.voxel_size, 0.5, 0.1);
}

TEST(SyntheticScene, MeshIsOneClosedConsistentlyOrientedComponent) {
  expectClosedSingleComponent(standardScene());
}

TEST(SyntheticScene, TopologyHoldsWithoutWallWithNoiseAndForManyObjects) {
  SyntheticSceneSpec no_wall = makeSpec(20000, 3, 7);
  no_wall.back_wall = false;
  SyntheticSceneSpec noisy = makeSpec(20000, 4, 2);
  noisy.noise = 0.5;
  for (const SyntheticSceneSpec& spec :
       {no_wall, noisy, makeSpec(30000, 8, 5), makeSpec(8000, 1, 3)}) {
    SCOPED_TRACE("seed " + std::to_string(spec.seed) + ", " + std::to_string(spec.num_objects) +
                 " objects");
    const Generated g = generate(spec);
    expectClosedSingleComponent(g);
    ASSERT_EQ(static_cast<int>(g.scene.objects.size()), spec.num_objects);
  }
}

TEST(SyntheticScene, EveryFaceIsLabelledAndEveryObjectHasFaces) {
  const Generated& g = standardScene();
  const SyntheticScene& scene = g.scene;
  ASSERT_EQ(scene.face_labels.size(), static_cast<std::size_t>(scene.mesh.numFaces()));
  ASSERT_EQ(scene.objects.size(), 4u);
  std::map<std::int32_t, int> counts;
  for (std::int32_t label : scene.face_labels) ++counts[label];
  EXPECT_GT(counts[0], scene.mesh.numFaces() / 2) << "the support should hold most faces";
  const std::set<std::string> shapes{"box", "cylinder", "sphere", "cup", "capsule"};
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SyntheticObject& object = scene.objects[k];
    EXPECT_EQ(object.label, static_cast<int>(k + 1));
    EXPECT_TRUE(shapes.count(object.shape)) << object.shape;
    EXPECT_GT(counts[object.label], 300) << "object " << object.label;
  }
  for (const auto& [label, count] : counts) {
    EXPECT_GE(label, 0);
    EXPECT_LE(label, 4);
  }
  // The first objects are drawn without repeating a shape.
  std::set<std::string> drawn;
  for (const SyntheticObject& object : scene.objects) drawn.insert(object.shape);
  EXPECT_EQ(drawn.size(), scene.objects.size());
}

TEST(SyntheticScene, LabelsLieOnTheirPrimitives) {
  const Generated& g = standardScene();
  const SyntheticScene& scene = g.scene;
  const double h = scene.voxel_size;
  double behind_all_objects = -1e9;
  for (const SyntheticObject& object : scene.objects) {
    behind_all_objects = std::max(behind_all_objects, object.centre.y() + object.radius);
  }
  int support_on_wall = 0;
  for (std::int32_t f = 0; f < g.graph.numNodes(); ++f) {
    const Eigen::Vector3d& c = g.graph.positions[f];
    const std::int32_t label = scene.face_labels[f];
    if (label > 0) {
      const SyntheticObject& object = scene.objects[label - 1];
      ASSERT_LT((c - object.centre).norm(), object.radius + 2.0 * h)
          << "face " << f << " labelled " << label << " is far from its " << object.shape;
      ASSERT_GT(c.z(), -2.0 * h) << "face " << f << " labelled " << label << " is under the table";
    } else {
      // Support faces are on or under the table top (z = 0), or on the wall behind the objects.
      const bool on_floor = c.z() < 2.0 * h;
      const bool on_wall = c.y() > behind_all_objects;
      ASSERT_TRUE(on_floor || on_wall) << "support face " << f << " at " << c.transpose();
      if (!on_floor) ++support_on_wall;
    }
  }
  EXPECT_GT(support_on_wall, 0) << "the back wall is missing";
  // Objects stand near each other: each one's nearest neighbour is closer than its own
  // size plus the neighbour's, yet they never share a face edge (they do not touch).
  for (const SyntheticObject& object : scene.objects) {
    double nearest = 1e9;
    for (const SyntheticObject& other : scene.objects) {
      if (other.label != object.label) {
        nearest =
            std::min(nearest, (other.centre - object.centre).norm() - other.radius - object.radius);
      }
    }
    EXPECT_LT(nearest, 2.0 * object.radius) << "object " << object.label << " stands alone";
  }
  for (std::int32_t i = 0; i < g.graph.numNodes(); ++i) {
    for (std::int64_t k = g.graph.offsets[i]; k < g.graph.offsets[i + 1]; ++k) {
      const std::int32_t a = scene.face_labels[i], b = scene.face_labels[g.graph.neighbors[k]];
      ASSERT_TRUE(a == b || a == 0 || b == 0) << "objects " << a << " and " << b << " touch";
    }
  }
}

TEST(SyntheticScene, ObjectFacesFaceAwayFromTheirObject) {
  // Above the crease at their foot, the convex objects' faces have outward normals pointing
  // away from the object's centre; support faces wrongly given to an object would not.
  const Generated& g = standardScene();
  for (const SyntheticObject& object : g.scene.objects) {
    if (object.shape == "cup") continue;  // its cavity faces point inwards
    int faces = 0, outward = 0;
    for (std::int32_t f = 0; f < g.graph.numNodes(); ++f) {
      if (g.scene.face_labels[f] != object.label) continue;
      if (g.graph.positions[f].z() < 2.0 * g.scene.voxel_size) continue;
      ++faces;
      if (g.graph.normals[f].dot(g.graph.positions[f] - object.centre) > 0.0) ++outward;
    }
    EXPECT_GT(outward, 0.99 * faces) << "object " << object.label << " (" << object.shape << ")";
  }
}

TEST(SyntheticScene, CamerasLookAtTheirObjectFromAboveAndInFront) {
  const Generated& g = standardScene();
  for (const SyntheticObject& object : g.scene.objects) {
    SCOPED_TRACE("object " + std::to_string(object.label));
    for (const BoxPrompt* box : {&object.loose_box, &object.tight_box}) {
      EXPECT_NO_THROW(validateBoxPrompt(*box));
      EXPECT_FALSE(box->depth.has_value());
      const PinholeCamera& camera = box->camera;
      EXPECT_EQ(camera.width, 640);
      EXPECT_EQ(camera.height, 480);
      EXPECT_EQ(camera.fx, 525.0);
      EXPECT_EQ(camera.fy, 525.0);
      EXPECT_EQ(camera.cx, 319.5);
      EXPECT_EQ(camera.cy, 239.5);
      // A rigid transform.
      const Eigen::Matrix3d rotation = camera.world_to_camera.topLeftCorner<3, 3>();
      EXPECT_TRUE((rotation * rotation.transpose()).isIdentity(1e-9));
      EXPECT_NEAR(rotation.determinant(), 1.0, 1e-9);
    }
    const PinholeCamera& camera = object.loose_box.camera;
    EXPECT_TRUE(camera.world_to_camera.isApprox(object.tight_box.camera.world_to_camera));
    // The centre projects to the image centre; the camera is above it, at 30-45 degrees of
    // elevation, on the front (-y) side, with the image's "down" pointing down in the world.
    const Eigen::Vector3d c = camera.toCamera(object.centre);
    ASSERT_GT(c.z(), 0.0);
    EXPECT_LT((camera.project(c) - Eigen::Vector2d(319.5, 239.5)).norm(), 1e-6);
    const Eigen::Vector3d eye = camera.centre();
    const Eigen::Vector3d offset = eye - object.centre;
    const double elevation = std::asin(offset.z() / offset.norm()) * 180.0 / 3.14159265358979323846;
    EXPECT_GE(elevation, 30.0 - 1e-9);
    EXPECT_LE(elevation, 45.0 + 1e-9);
    EXPECT_LT(eye.y(), object.centre.y());
    const Eigen::Vector3d down = camera.world_to_camera.block<1, 3>(1, 0).transpose();
    EXPECT_LT(down.z(), 0.0);
    // The object spans about a third of the image height (its longer side in the image).
    const PixelRect& tight = object.tight_box.rect;
    const double span = std::max(tight.u_max - tight.u_min, tight.v_max - tight.v_min);
    EXPECT_GT(span, 0.2 * 480);
    EXPECT_LT(span, 0.55 * 480);
  }
}

TEST(SyntheticScene, LooseBoxHoldsItsObjectAndNoOtherWhole) {
  const Generated& g = standardScene();
  const SyntheticScene& scene = g.scene;
  const std::size_t num_labels = scene.objects.size() + 1;
  int boxes_with_neighbours = 0;
  for (const SyntheticObject& object : scene.objects) {
    SCOPED_TRACE("object " + std::to_string(object.label));
    std::vector<int> inside(num_labels, 0), total(num_labels, 0), in_tight(num_labels, 0);
    for (std::int32_t f = 0; f < g.graph.numNodes(); ++f) {
      const std::int32_t label = scene.face_labels[f];
      ++total[label];
      if (object.loose_box.contains(g.graph.positions[f])) ++inside[label];
      if (object.tight_box.contains(g.graph.positions[f])) ++in_tight[label];
    }
    EXPECT_EQ(inside[object.label], total[object.label]) << "loose box misses own faces";
    EXPECT_EQ(in_tight[object.label], total[object.label]) << "tight box misses own faces";
    EXPECT_GT(inside[0], total[object.label] / 4) << "the loose box should hold support faces";
    bool neighbour = false;
    for (std::size_t other = 1; other < num_labels; ++other) {
      if (static_cast<int>(other) == object.label) continue;
      EXPECT_LT(inside[other], total[other]) << "object " << other << " lies wholly in the box";
      if (inside[other] > 0) neighbour = true;
    }
    boxes_with_neighbours += neighbour;
    // The loose box is the tight one grown by 15% of its size on each side.
    const PixelRect& t = object.tight_box.rect;
    const PixelRect& l = object.loose_box.rect;
    const double du = 0.15 * (t.u_max - t.u_min), dv = 0.15 * (t.v_max - t.v_min);
    EXPECT_NEAR(l.u_min, t.u_min - du, 1e-9);
    EXPECT_NEAR(l.u_max, t.u_max + du, 1e-9);
    EXPECT_NEAR(l.v_min, t.v_min - dv, 1e-9);
    EXPECT_NEAR(l.v_max, t.v_max + dv, 1e-9);
    // The tight box is tight: its sides touch the object's projected centroids.
    double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
    for (std::int32_t f = 0; f < g.graph.numNodes(); ++f) {
      if (scene.face_labels[f] != object.label) continue;
      const Eigen::Vector2d p =
          object.tight_box.camera.project(object.tight_box.camera.toCamera(g.graph.positions[f]));
      u_min = std::min(u_min, p.x());
      u_max = std::max(u_max, p.x());
      v_min = std::min(v_min, p.y());
      v_max = std::max(v_max, p.y());
    }
    EXPECT_NEAR(u_min, t.u_min, 1e-9);
    EXPECT_NEAR(u_max, t.u_max, 1e-9);
    EXPECT_NEAR(v_min, t.v_min, 1e-9);
    EXPECT_NEAR(v_max, t.v_max, 1e-9);
  }
  EXPECT_GE(boxes_with_neighbours, 1) << "no loose box holds part of a neighbour";
}

TEST(SyntheticScene, BoxMarginSetsTheLooseBox) {
  SyntheticSceneSpec spec = makeSpec(10000, 2, 4);
  spec.box_margin = 0.0;
  const SyntheticScene scene = generateSyntheticScene(spec);
  for (const SyntheticObject& object : scene.objects) {
    EXPECT_EQ(object.loose_box.rect.u_min, object.tight_box.rect.u_min);
    EXPECT_EQ(object.loose_box.rect.v_max, object.tight_box.rect.v_max);
  }
}

TEST(SyntheticScene, ObjectsMeetTheSupportInAConcaveCrease) {
  const Generated& g = standardScene();
  for (const SyntheticObject& object : g.scene.objects) {
    SCOPED_TRACE("object " + std::to_string(object.label) + " (" + object.shape + ")");
    int links = 0, concave = 0;
    double bend = 0.0, concave_bend = 0.0;  // weighted by 1 - cos(angle between normals)
    for (std::int32_t i = 0; i < g.graph.numNodes(); ++i) {
      if (g.scene.face_labels[i] != object.label) continue;
      for (std::int64_t k = g.graph.offsets[i]; k < g.graph.offsets[i + 1]; ++k) {
        const std::int32_t j = g.graph.neighbors[k];
        if (g.scene.face_labels[j] != 0) continue;
        const Eigen::Vector3d dn = g.graph.normals[i] - g.graph.normals[j];
        const Eigen::Vector3d dc = g.graph.positions[i] - g.graph.positions[j];
        const double weight = 1.0 - g.graph.normals[i].dot(g.graph.normals[j]);
        ++links;
        bend += weight;
        if (!(dn.dot(dc) > 0.0)) {
          ++concave;
          concave_bend += weight;
        }
      }
    }
    ASSERT_GT(links, 10) << "the object does not meet the support";
    EXPECT_GT(static_cast<double>(concave) / links, 0.65) << concave << " of " << links;
    EXPECT_GT(concave_bend / bend, 0.8);
    // The crease is sharp: a mean angle between the normals across it of about 30 degrees or
    // more (marching cubes cuts a right-angled crease into two folds of about 45 degrees).
    EXPECT_GT(bend / links, 1.0 - std::cos(28.0 * 3.14159265358979323846 / 180.0));
  }
}

TEST(SyntheticScene, SameSpecGivesTheSameSceneAndSeedsDiffer) {
  const SyntheticSceneSpec spec = makeSpec(15000, 4, 11);
  const SyntheticScene a = generateSyntheticScene(spec);
  const SyntheticScene b = generateSyntheticScene(spec);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  EXPECT_TRUE(a.mesh.points == b.mesh.points);
  EXPECT_EQ(a.mesh.face_vertices, b.mesh.face_vertices);
  EXPECT_EQ(a.mesh.face_offsets, b.mesh.face_offsets);
  EXPECT_EQ(a.face_labels, b.face_labels);
  EXPECT_EQ(a.voxel_size, b.voxel_size);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t k = 0; k < a.objects.size(); ++k) {
    EXPECT_EQ(a.objects[k].shape, b.objects[k].shape);
    EXPECT_EQ(a.objects[k].centre, b.objects[k].centre);
    EXPECT_EQ(a.objects[k].loose_box.camera.world_to_camera,
              b.objects[k].loose_box.camera.world_to_camera);
    EXPECT_EQ(a.objects[k].loose_box.rect.u_min, b.objects[k].loose_box.rect.u_min);
    EXPECT_EQ(a.objects[k].loose_box.rect.v_max, b.objects[k].loose_box.rect.v_max);
  }
  SyntheticSceneSpec other = spec;
  other.seed = 12;
  const SyntheticScene c = generateSyntheticScene(other);
  EXPECT_FALSE(a.mesh.points.size() == c.mesh.points.size() && a.mesh.points == c.mesh.points);
  bool objects_differ = false;
  for (std::size_t k = 0; k < a.objects.size(); ++k) {
    objects_differ |= a.objects[k].shape != c.objects[k].shape ||
                      !a.objects[k].centre.isApprox(c.objects[k].centre);
  }
  EXPECT_TRUE(objects_differ);
}

TEST(SyntheticScene, NoiseMovesVerticesAlongNormalsOnly) {
  SyntheticSceneSpec spec = makeSpec(15000, 3, 9);
  const SyntheticScene clean = generateSyntheticScene(spec);
  spec.noise = 0.5;
  const SyntheticScene noisy = generateSyntheticScene(spec);
  // Same surface, labels and prompts' cameras; vertices displaced by about 0.5 voxel (rms).
  ASSERT_EQ(clean.mesh.face_vertices, noisy.mesh.face_vertices);
  EXPECT_EQ(clean.face_labels, noisy.face_labels);
  ASSERT_EQ(clean.mesh.points.size(), noisy.mesh.points.size());
  double squared = 0.0;
  for (std::size_t p = 0; p < clean.mesh.points.size(); ++p) {
    squared += (noisy.mesh.points[p] - clean.mesh.points[p]).cast<double>().squaredNorm();
  }
  const double rms = std::sqrt(squared / clean.mesh.points.size()) / clean.voxel_size;
  EXPECT_NEAR(rms, 0.5, 0.05);
}

TEST(SyntheticScene, InvalidSpecThrowsNamingTheField) {
  auto expectThrowNaming = [](const SyntheticSceneSpec& spec, const std::string& field) {
    try {
      generateSyntheticScene(spec);
      ADD_FAILURE() << "no exception for a bad " << field;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
    }
  };
  SyntheticSceneSpec spec;
  spec.target_faces = 10;
  expectThrowNaming(spec, "target_faces");
  spec = SyntheticSceneSpec();
  spec.target_faces = 1000000000;
  expectThrowNaming(spec, "target_faces");
  spec = SyntheticSceneSpec();
  spec.num_objects = 0;
  expectThrowNaming(spec, "num_objects");
  spec.num_objects = 9;
  expectThrowNaming(spec, "num_objects");
  spec = SyntheticSceneSpec();
  spec.noise = -0.1;
  expectThrowNaming(spec, "noise");
  spec.noise = std::nan("");
  expectThrowNaming(spec, "noise");
  spec = SyntheticSceneSpec();
  spec.box_margin = -0.5;
  expectThrowNaming(spec, "box_margin");
  spec.box_margin = std::numeric_limits<double>::infinity();
  expectThrowNaming(spec, "box_margin");
}

}  // namespace
}  // namespace grabcut3d
