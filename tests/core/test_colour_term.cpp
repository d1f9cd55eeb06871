// The colour term: its costs, the cut it gives (the least energy with the term), and the
// extraction of a patch that differs from its surroundings only in colour, through the solver
// and through GrabCut3DMesh with a coloured PCL mesh.

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <pcl/conversions.h>
#include <pcl/point_types.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "grabcut3d/binary_scores.h"
#include "grabcut3d/colour_term.h"
#include "grabcut3d/data_term.h"
#include "grabcut3d/error.h"
#include "grabcut3d/grabcut3d_mesh.h"
#include "grabcut3d/io.h"
#include "grabcut3d/mesh_colours.h"
#include "grabcut3d/mesh_conversion.h"
#include "grabcut3d/mesh_graph.h"
#include "grabcut3d/segmentation.h"
#include "random_graphs.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

const Eigen::Vector3f kRed(0.8f, 0.1f, 0.1f), kGreen(0.3f, 0.5f, 0.3f);

bool inSquare(const Eigen::Vector3d& p, double lo, double hi) {
  return p.x() > lo && p.x() < hi && p.y() > lo && p.y() < hi;
}

// A flat 30 x 30 grid: the initial foreground F is the faces of [5, 25]^2, a red patch
// [11, 19]^2 lies inside it, everything else is green. Geometry cannot tell the patch from the
// rest of F: only colour can.
struct FlatScene {
  std::shared_ptr<SurfaceGraph> graph;
  std::vector<std::uint8_t> foreground, red;
};

FlatScene flatScene() {
  FlatScene scene;
  const MeshArrays mesh = testing::grid(30, 30);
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
BoxPrompt flatSceneBox() {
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

Parameters flatSceneParameters(double colour_weight) {
  Parameters parameters;
  // A weak smoothness: at the default the cheapest cut of a flat patch is no object at all.
  parameters.gamma = 10.0;
  parameters.colour_weight = colour_weight;
  return parameters;
}

TEST(ColourTerm, CostsLieInZeroToTheWeightAndFavourTheMatchingModel) {
  const FlatScene scene = flatScene();
  const SurfaceGraph& graph = *scene.graph;
  Parameters parameters;
  parameters.colour_weight = 3.0;
  // F = the red patch; the rest's samples = F and its one-ring: green.
  const std::vector<std::uint8_t> region = colourSampleRegion(graph, scene.red);
  const ColourTerm term = computeColourTerm(graph, scene.red, region, parameters);
  ASSERT_TRUE(term.active());
  int ring = 0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    ring += region[i] && !scene.red[i];
    if (!scene.red[i]) {
      EXPECT_EQ(term.object_cost[i], 0.0);
      EXPECT_EQ(term.background_cost[i], 0.0);
      continue;
    }
    EXPECT_GE(term.object_cost[i], 0.0);
    EXPECT_GE(term.background_cost[i], 0.0);
    EXPECT_NEAR(term.object_cost[i] + term.background_cost[i], 3.0, 1e-12);
    EXPECT_GT(term.excess(i), 2.9);  // red is the object's colour, not the rest's
  }
  EXPECT_GT(ring, 0);
  // Inactive: no weight, no colours, no rest to sample.
  parameters.colour_weight = 0.0;
  EXPECT_FALSE(computeColourTerm(graph, scene.red, region, parameters).active());
  parameters.colour_weight = 3.0;
  SurfaceGraph colourless = graph;
  colourless.colours.clear();
  EXPECT_FALSE(computeColourTerm(colourless, scene.red, region, parameters).active());
  EXPECT_FALSE(computeColourTerm(graph, scene.red, scene.red, parameters).active());
  SurfaceGraph short_colours = graph;
  short_colours.colours.pop_back();
  EXPECT_THROW(computeColourTerm(short_colours, scene.red, region, parameters), Error);
}

TEST(ColourTerm, ParametersOutOfRangeAreNamed) {
  auto message = [](const Parameters& p) {
    try {
      validateParameters(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Parameters p;
  EXPECT_EQ(message(p), "");
  for (double bad :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    p.colour_weight = bad;
    EXPECT_NE(message(p).find("colour_weight"), std::string::npos) << bad;
  }
  p.colour_weight = 2.0;
  EXPECT_EQ(message(p), "");
  for (int bad : {0, 17}) {
    p.colour_components = bad;
    EXPECT_NE(message(p).find("colour_components"), std::string::npos) << bad;
  }
  p.colour_components = 16;
  EXPECT_EQ(message(p), "");
  p.colour_weight = -1.0;
  EXPECT_THROW(GrabCutSolver(flatScene().graph, p), Error);
}

// With the term, one cut still has the least energy of all labellings (the term included).
TEST(ColourTerm, OneCutHasTheMinimumEnergyWithTheTerm) {
  std::mt19937 random(17);
  std::uniform_real_distribution<float> channel(0.0f, 1.0f);
  int active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 4 + trial % 12;  // up to 15 nodes
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(n, 3.0, random));
    for (int i = 0; i < n; ++i)
      graph->colours.emplace_back(channel(random), channel(random), channel(random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(n, 0.6, random);
    Parameters parameters;
    parameters.max_iterations = 1;
    parameters.keep_largest_component = false;
    parameters.gamma = 0.5 + trial % 3;
    parameters.colour_weight = 0.5 + trial % 4;
    parameters.colour_components = 1 + trial % 3;
    const SegmentationResult result = GrabCutSolver(graph, parameters).segment(foreground);
    const DataTerm data = computeDataTerm(*graph, result.weights, foreground, parameters);
    const ColourTerm colour =
        computeColourTerm(*graph, foreground, colourSampleRegion(*graph, foreground), parameters);
    EXPECT_EQ(result.colour_active, colour.active());
    active += colour.active();
    double best = std::numeric_limits<double>::infinity();
    std::vector<std::uint8_t> labels(n);
    for (std::uint32_t code = 0; code < (1u << n); ++code) {
      for (int i = 0; i < n; ++i) labels[i] = (code >> i) & 1u;
      best = std::min(best, segmentationEnergy(*graph, result.weights, data, foreground, labels,
                                               parameters, colour));
    }
    EXPECT_NEAR(result.energy, best, 1e-9 * (1 + best)) << "trial " << trial;
  }
  EXPECT_GT(active, 30);
}

TEST(ColourTerm, TheRedPatchIsChosenWithTheTermAndNotWithout) {
  const FlatScene scene = flatScene();
  const SegmentationResult off =
      GrabCutSolver(scene.graph, flatSceneParameters(0.0)).segment(scene.foreground);
  const SegmentationResult on =
      GrabCutSolver(scene.graph, flatSceneParameters(10.0)).segment(scene.foreground);
  EXPECT_FALSE(off.colour_active);
  EXPECT_TRUE(on.colour_active);
  const double iou_off = scoreBinary(off.labels, scene.red).iou();
  const double iou_on = scoreBinary(on.labels, scene.red).iou();
  EXPECT_LT(iou_off, 0.5);
  EXPECT_GT(iou_on, 0.95);
  // Deterministic.
  const SegmentationResult again =
      GrabCutSolver(scene.graph, flatSceneParameters(10.0)).segment(scene.foreground);
  EXPECT_EQ(again.labels, on.labels);
  EXPECT_EQ(again.energy, on.energy);
  // A graph without colours ignores the weight.
  auto colourless = std::make_shared<SurfaceGraph>(*scene.graph);
  colourless->colours.clear();
  const SegmentationResult ignored =
      GrabCutSolver(colourless, flatSceneParameters(10.0)).segment(scene.foreground);
  EXPECT_FALSE(ignored.colour_active);
  EXPECT_EQ(ignored.labels, off.labels);
  EXPECT_EQ(ignored.energy, off.energy);
}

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
