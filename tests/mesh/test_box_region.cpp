// The box region read in place: the per-vertex plane pre-test gives exactly the faces the
// centroid test gives, through every mesh layout, and the region's own mesh gives the graph of
// the region link for link.

#include <gtest/gtest.h>

#include <random>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/mesh/box_region.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/mesh/mesh_view.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// Random polygons of 3 to 6 corners (non-planar, non-convex, some with a repeated corner)
// over random vertices in [-1, 1]^3 shifted by `offset`, and a few degenerate triangles.
MeshArrays randomMesh(std::mt19937& random, int points, int faces, float offset) {
  MeshArrays mesh;
  std::uniform_real_distribution<float> coordinate(-1.0f, 1.0f);
  for (int v = 0; v < points; ++v)
    mesh.points.emplace_back(coordinate(random) + offset, coordinate(random),
                             coordinate(random) + offset);
  std::uniform_int_distribution<int> vertex(0, points - 1), size(3, 6);
  for (int f = 0; f < faces; ++f) {
    const int corners = f % 4 == 0 ? 3 : size(random);
    for (int k = 0; k < corners; ++k) mesh.face_vertices.push_back(vertex(random));
    if (f % 97 == 0) mesh.face_vertices.back() = mesh.face_vertices[mesh.face_offsets.back()];
    mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_vertices.size()));
  }
  return mesh;
}

// A camera at a random point looking at `target`, a random rectangle, sometimes a depth range.
BoxPrompt randomBox(std::mt19937& random, const Eigen::Vector3d& target) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d eye = target + 3.0 * Eigen::Vector3d::Random().normalized();
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d right = forward.unitOrthogonal();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d rotation;
  rotation.row(0) = right;
  rotation.row(1) = down;
  rotation.row(2) = forward;
  BoxPrompt box;
  box.camera.world_to_camera.topLeftCorner<3, 3>() = rotation;
  box.camera.world_to_camera.topRightCorner<3, 1>() = -rotation * eye;
  const double u = 640 * unit(random), v = 480 * unit(random);
  box.rect = {u * 0.5, v * 0.5, u * 0.5 + 40 + 300 * unit(random),
              v * 0.5 + 40 + 200 * unit(random)};
  if (unit(random) < 0.3) box.depth = std::make_pair(2.0 + unit(random), 3.5 + unit(random));
  return box;
}

std::vector<std::int32_t> byCentroids(const MeshArrays& mesh, const std::vector<BoxPrompt>& boxes) {
  const std::vector<std::uint8_t> mask = insideAllFrusta(faceCentroids(mesh), boxes);
  std::vector<std::int32_t> faces;
  for (std::size_t f = 0; f < mask.size(); ++f)
    if (mask[f]) faces.push_back(static_cast<std::int32_t>(f));
  return faces;
}

vtkSmartPointer<vtkPolyData> doublePolyData(const MeshArrays& mesh) {
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  for (const Eigen::Vector3f& p : mesh.points) coordinates->InsertNextTuple3(p.x(), p.y(), p.z());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    polys->InsertNextCell(static_cast<int>(mesh.face_offsets[f + 1] - mesh.face_offsets[f]));
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k)
      polys->InsertCellPoint(mesh.face_vertices[k]);
  }
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetPolys(polys);
  return polydata;
}

TEST(BoxRegion, VertexPretestGivesTheFacesOfTheCentroidTest) {
  std::mt19937 random(7);
  std::int64_t compared = 0, inside = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Far from the origin in some trials: the margin must follow the coordinates' magnitude.
    const float offset = trial % 3 == 0 ? 1000.0f : 0.0f;
    const MeshArrays mesh = randomMesh(random, 300, 2000, offset);
    const Eigen::Vector3d target(offset, 0, offset);
    std::vector<BoxPrompt> boxes;
    // 1, 2, 3 and 9 boxes: every width of the outside code, and boxes beyond its 8.
    const int count = std::vector<int>{1, 2, 3, 9}[trial % 4];
    for (int b = 0; b < count; ++b) boxes.push_back(randomBox(random, target));
    if (count == 9) {
      for (BoxPrompt& box : boxes) box.rect = {0, 0, 640, 480};  // keep the intersection
    }
    const std::vector<std::int32_t> expected = byCentroids(mesh, boxes);
    const MeshView view = viewOfMeshArrays(mesh);
    EXPECT_EQ(facesInsideAllFrusta(view, scanVertices(view), boxes), expected) << trial;
    const pcl::PolygonMesh pcl_mesh = polygonMeshFromArrays(mesh);
    const MeshView pcl_view = viewOfPolygonMesh(pcl_mesh);
    EXPECT_EQ(facesInsideAllFrusta(pcl_view, scanVertices(pcl_view), boxes), expected) << trial;
    const auto polydata = doublePolyData(mesh);
    const MeshView vtk_view = viewOfPolyData(polydata);
    EXPECT_EQ(vtk_view.point_type, MeshView::Scalar::Float64);
    EXPECT_EQ(facesInsideAllFrusta(vtk_view, scanVertices(vtk_view), boxes), expected) << trial;
    compared += mesh.numFaces();
    inside += static_cast<std::int64_t>(expected.size());
  }
  // The boxes held faces and missed faces: both sides of the test were exercised.
  EXPECT_GT(inside, compared / 50);
  EXPECT_LT(inside, compared / 2);
}

TEST(BoxRegion, FacesOnTheFrustumBoundaryGetTheExactTest) {
  // A grid in the plane z = 2 seen by the identity camera; the rectangle's sides run through
  // grid vertices and centroids, where the pre-test must defer to BoxPrompt::contains.
  MeshArrays mesh = testing::grid(40, 40);
  for (Eigen::Vector3f& p : mesh.points) p = {(p.x() - 20) / 20, (p.y() - 20) / 20, 2.0f};
  BoxPrompt box;
  box.camera.cx = 320;
  box.camera.cy = 240;
  box.camera.fx = box.camera.fy = 400;
  // u = 400 x / 2 + 320: x = 0.25 gives u = 370 exactly, a grid line; x = -0.5 gives 220.
  box.rect = {220, 240, 370, 300};
  const MeshView view = viewOfMeshArrays(mesh);
  EXPECT_EQ(facesInsideAllFrusta(view, scanVertices(view), {box}), byCentroids(mesh, {box}));
}

TEST(BoxRegion, RegionMeshGivesTheGraphOfTheRegion) {
  std::mt19937 random(11);
  const MeshArrays mesh = testing::grid(30, 30);
  MeshArrays lifted = mesh;
  for (Eigen::Vector3f& p : lifted.points) p = {p.x() / 30 - 0.5f, p.y() / 30 - 0.5f, 0.0f};
  for (int trial = 0; trial < 10; ++trial) {
    const BoxPrompt box = randomBox(random, Eigen::Vector3d::Zero());
    const MeshView view = viewOfMeshArrays(lifted);
    const std::vector<std::int32_t> inside = facesInsideAllFrusta(view, scanVertices(view), {box});
    std::vector<std::uint8_t> mask(lifted.numFaces(), 0);
    for (std::int32_t f : inside) mask[f] = 1;
    const BoxRegion region = boxRegion(view, inside);
    ASSERT_EQ(region.faces, faceRegion(lifted, mask));
    for (std::size_t k = 0; k < region.faces.size(); ++k)
      EXPECT_EQ(region.foreground[k], mask[region.faces[k]]);
    const SurfaceGraph expected = buildFaceGraph(lifted, region.faces);
    const SurfaceGraph graph = buildFaceGraph(region.mesh);
    EXPECT_EQ(graph.positions, expected.positions);
    EXPECT_EQ(graph.normals, expected.normals);
    EXPECT_EQ(graph.offsets, expected.offsets);
    EXPECT_EQ(graph.neighbors, expected.neighbors);
    EXPECT_EQ(graph.geodesic, expected.geodesic);
  }
}

TEST(BoxRegion, BadMeshesGiveTheErrorsOfTheCentroidPass) {
  BoxPrompt box;
  box.rect = {0, 0, 640, 480};
  auto message = [&](const MeshArrays& mesh) {
    try {
      const MeshView view = viewOfMeshArrays(mesh);
      facesInsideAllFrusta(view, scanVertices(view), {box});
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  // faceCentroids checks every face, then every vertex (used or not), as the frustum test of
  // the whole mesh did before the pre-test.
  auto centroid_message = [&](const MeshArrays& mesh) {
    try {
      faceCentroids(mesh);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  MeshArrays short_face = testing::tetrahedron();
  short_face.addFace({0, 1});
  MeshArrays out_of_range = testing::tetrahedron();
  out_of_range.addFace({0, 1, 9});
  MeshArrays not_finite = testing::tetrahedron();
  not_finite.points.emplace_back(0.0f, std::nanf(""), 0.0f);  // unused, still an error
  MeshArrays both = out_of_range;
  both.points[1].x() = std::numeric_limits<float>::infinity();  // the face error comes first
  for (const MeshArrays* mesh : {&short_face, &out_of_range, &not_finite, &both}) {
    EXPECT_NE(message(*mesh), "no error");
    EXPECT_EQ(message(*mesh), centroid_message(*mesh));
  }
  EXPECT_THROW(facesInsideAllFrusta(viewOfMeshArrays(testing::tetrahedron()), {}, {}), Error);
}

TEST(BoxRegion, BothGrabCutModesRejectAnUnusedNonFiniteVertex) {
  MeshArrays mesh = testing::grid(4, 4);
  for (Eigen::Vector3f& p : mesh.points) p = {p.x() / 4 - 0.5f, p.y() / 4 - 0.5f, 2.0f};
  mesh.points.emplace_back(std::nanf(""), 0.0f, 0.0f);  // no face uses it
  auto polygon_mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(mesh));
  BoxPrompt box;
  box.rect = {0, 0, 640, 480};
  for (bool restrict : {true, false}) {
    GrabCut3DMesh grabcut;
    grabcut.setInputMesh(polygon_mesh);
    grabcut.setRestrictToBoxRegion(restrict);
    grabcut.setBoxes({box});
    pcl::PointIndices faces;
    try {
      grabcut.segment(faces);
      ADD_FAILURE() << "no error, restrict " << restrict;
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find("vertex 25 has a non-finite coordinate"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace grabcut3d
