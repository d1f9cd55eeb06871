// Mesh colours: per-vertex colours of PCL and VTK meshes, averaged per face, kept through
// save and load, and the colour term through both paths of GrabCut3DMesh.

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <pcl/conversions.h>
#include <pcl/point_types.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "flat_scene.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_colours.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "test_meshes.h"
namespace grabcut3d {
namespace {

using namespace testing;

// The same scene as a PCL mesh with per-vertex rgb, through both paths of GrabCut3DMesh.
pcl::PolygonMesh colouredGrid() {
  const MeshArrays arrays = testing::grid(30, 30);
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (const Eigen::Vector3f& p : arrays.points) {
    pcl::PointXYZRGB point;
    point.x = p.x(), point.y = p.y(), point.z = p.z();
    const bool red = p.x() >= 11 && p.x() <= 19 && p.y() >= 11 && p.y() <= 19;
    const Eigen::Vector3f c = 255.0f * (red ? kRed : kGreen);
    point.r = std::uint8_t(std::lround(c.x()));
    point.g = std::uint8_t(std::lround(c.y()));
    point.b = std::uint8_t(std::lround(c.z()));
    cloud.push_back(point);
  }
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(cloud, mesh.cloud);
  for (std::int32_t f = 0; f < arrays.numFaces(); ++f) {
    pcl::Vertices face;
    for (std::int64_t k = arrays.face_offsets[f]; k < arrays.face_offsets[f + 1]; ++k)
      face.vertices.push_back(arrays.face_vertices[k]);
    mesh.polygons.push_back(face);
  }
  return mesh;
}

TEST(MeshColours, VertexColoursAreReadAndFacesAverageThem) {
  const pcl::PolygonMesh mesh = colouredGrid();
  const std::vector<Eigen::Vector3f> vertices = vertexColours(mesh.cloud);
  ASSERT_EQ(vertices.size(), 31u * 31u);
  EXPECT_NEAR(vertices[0].x(), 77 / 255.0f, 1e-6);  // 0.3 * 255 = 76.5, rounded up
  EXPECT_NEAR(vertices[0].y(), 128 / 255.0f, 1e-6);
  EXPECT_NEAR(vertices[11 * 31 + 11].x(), 204 / 255.0f, 1e-6);
  EXPECT_NEAR(vertices[11 * 31 + 11].z(), 26 / 255.0f, 1e-6);
  const MeshView view = viewOfPolygonMesh(mesh);
  const std::vector<Eigen::Vector3f> faces = faceColours(view, vertices);
  ASSERT_EQ(faces.size(), mesh.polygons.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const auto v : mesh.polygons[f].vertices) mean += vertices[v] / 3.0f;
    EXPECT_LT((faces[f] - mean).norm(), 1e-6) << "face " << f;
  }
  // A chosen list of faces, in its order.
  const std::vector<Eigen::Vector3f> two = faceColours(view, vertices, {5, 2});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], faces[5]);
  EXPECT_EQ(two[1], faces[2]);
  // No colour field: no colours. Mismatched colours: an error.
  pcl::PolygonMesh plain;
  pcl::toPCLPointCloud2(pcl::PointCloud<pcl::PointXYZ>(), plain.cloud);
  EXPECT_TRUE(vertexColours(plain.cloud).empty());
  EXPECT_TRUE(faceColours(view, {}).empty());
  EXPECT_THROW(faceColours(view, std::vector<Eigen::Vector3f>(3)), Error);
  EXPECT_THROW(faceColours(view, vertices, {int(faces.size())}), Error);
  // rgba too (PCL's XYZRGBA layout).
  pcl::PointCloud<pcl::PointXYZRGBA> rgba(1, 1);
  rgba[0].r = 10, rgba[0].g = 20, rgba[0].b = 30, rgba[0].a = 255;
  pcl::PCLPointCloud2 rgba_cloud;
  pcl::toPCLPointCloud2(rgba, rgba_cloud);
  const auto read = vertexColours(rgba_cloud);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_LT((read[0] - Eigen::Vector3f(10, 20, 30) / 255.0f).norm(), 1e-6);
}

TEST(MeshColours, AColouredPlyKeepsItsColoursThroughSaveAndLoad) {
  const pcl::PolygonMesh mesh = colouredGrid();
  const std::string path = ::testing::TempDir() + "grabcut3d_coloured_grid.ply";
  saveMeshPLY(path, mesh);
  const pcl::PolygonMesh loaded = loadMesh(path);
  std::remove(path.c_str());
  EXPECT_EQ(vertexColours(loaded.cloud), vertexColours(mesh.cloud));
}

TEST(ColourTerm, GrabCut3DMeshReadsVertexColoursInBothPaths) {
  auto mesh = std::make_shared<pcl::PolygonMesh>(colouredGrid());
  const MeshArrays arrays = testing::grid(30, 30);
  std::vector<std::uint8_t> red;
  for (const auto& c : faceCentroids(arrays)) red.push_back(inSquare(c, 11, 19));
  GrabCut3DMesh region, whole;
  region.setInputMesh(mesh);
  whole.setInputMesh(mesh);
  whole.setRestrictToBoxRegion(false);
  for (GrabCut3DMesh* grabcut : {&region, &whole}) {
    grabcut->setBoxes({flatSceneBox()});
    grabcut->setParameters(flatSceneParameters(10.0));
  }
  pcl::PointIndices region_faces, whole_faces;
  region.segment(region_faces);
  whole.segment(whole_faces);
  EXPECT_TRUE(region.getResult().colour_active);
  EXPECT_EQ(region_faces.indices, whole_faces.indices);
  EXPECT_DOUBLE_EQ(region.getResult().energy, whole.getResult().energy);
  // Every red face is found and no green one; the faces at the patch's border mix both colours.
  const auto& labels = region.getResult().labels;
  const auto vertices = vertexColours(mesh->cloud);
  int red_found = 0, green_taken = 0, mixed = 0;
  for (std::size_t f = 0; f < labels.size(); ++f) {
    int red_corners = 0;
    for (const auto v : mesh->polygons[f].vertices) red_corners += vertices[v].x() > 0.5f;
    red_found += red_corners == 3 && labels[f];
    green_taken += red_corners == 0 && labels[f];
    mixed += red_corners == 1 || red_corners == 2;
  }
  EXPECT_EQ(red_found, 128);
  EXPECT_EQ(green_taken, 0);
  EXPECT_GT(mixed, 0);
  // The same mesh as VTK polydata with RGB point scalars gives the same faces.
  vtkSmartPointer<vtkPolyData> polydata = polyDataFromPolygonMesh(*mesh);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  for (const Eigen::Vector3f& c : vertices) {
    const Eigen::Vector3f bytes = (255.0f * c).array().round();
    rgb->InsertNextTuple3(bytes.x(), bytes.y(), bytes.z());
  }
  polydata->GetPointData()->SetScalars(rgb);
  ASSERT_EQ(vertexColours(polydata.Get()), vertices);
  GrabCut3DMesh from_vtk;
  from_vtk.setInputPolyData(polydata);
  from_vtk.setBoxes({flatSceneBox()});
  from_vtk.setParameters(flatSceneParameters(10.0));
  pcl::PointIndices vtk_faces;
  from_vtk.segment(vtk_faces);
  EXPECT_EQ(vtk_faces.indices, region_faces.indices);
  // Off: geometry alone takes (nearly) all of F.
  region.setParameters(flatSceneParameters(0.0));
  region.segment(region_faces);
  EXPECT_FALSE(region.getResult().colour_active);
  EXPECT_LT(scoreBinary(region.getResult().labels, red).iou(), 0.5);
}
}  // namespace
}  // namespace grabcut3d
