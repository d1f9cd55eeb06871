// Organized depth frames: the default camera, boxes in frame pixels, OrganizedFastMesh meshes
// with vertex i = pixel i, and a generated frame segmented through them.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/grabcut3d_cloud.h"
#include "grabcut3d/cloud/organized_mesh.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/evaluation/label_transfer.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/synthetic/synthetic_frame.h"

namespace grabcut3d {
namespace {

TEST(FrameCamera, KinectDefaultsScaleWithTheImage) {
  const PinholeCamera vga = kinectCamera();
  const PinholeCamera reference;
  EXPECT_EQ(vga.fx, reference.fx);
  EXPECT_EQ(vga.fy, reference.fy);
  EXPECT_EQ(vga.cx, reference.cx);
  EXPECT_EQ(vga.cy, reference.cy);
  EXPECT_EQ(vga.world_to_camera, Eigen::Matrix4d::Identity());
  const PinholeCamera qvga = kinectCamera(320, 240);
  EXPECT_DOUBLE_EQ(qvga.fx, 262.5);
  EXPECT_DOUBLE_EQ(qvga.cx, 159.5);
  EXPECT_DOUBLE_EQ(qvga.cy, 119.5);
  EXPECT_THROW(kinectCamera(0, 480), Error);
}

TEST(FrameCamera, PixelBoxesOutsideTheImageAreErrors) {
  const BoxPrompt box = pixelBox(kinectCamera(), {10, 20, 100, 200});
  EXPECT_EQ(box.rect.u_max, 100);
  EXPECT_TRUE(box.contains(Eigen::Vector3d((50 - 319.5) / 525.0, (100 - 239.5) / 525.0, 1.0)));
  EXPECT_THROW(pixelBox(kinectCamera(), {700, 10, 800, 100}), Error);
  EXPECT_THROW(pixelBox(kinectCamera(), {100, 10, 50, 100}), Error);  // inverted
}

/// A generated scene seen by object 1's box camera (the user's view), as a Kinect records it.
struct GeneratedFrame {
  SyntheticScene scene;
  SyntheticFrame frame;
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZRGBA>};
};

GeneratedFrame generatedFrame() {
  SyntheticSceneSpec spec;
  spec.target_faces = 40000;
  spec.num_objects = 3;
  spec.seed = 2;
  GeneratedFrame g;
  g.scene = generateSyntheticScene(spec);
  g.frame = renderSyntheticFrame(g.scene, g.scene.objects[0].loose_box.camera);
  *g.cloud = syntheticFrameCloud(g.frame);
  return g;
}

TEST(SyntheticFrame, DepthIsQuantisedAndPointsBackProjectToTheirPixels) {
  const GeneratedFrame g = generatedFrame();
  ASSERT_EQ(g.cloud->width, 640u);
  ASSERT_EQ(g.cloud->height, 480u);
  std::size_t seen = 0, object = 0;
  for (std::size_t i = 0; i < g.cloud->size(); ++i) {
    const auto& p = (*g.cloud)[i];
    if (g.frame.depth_mm[i] == 0) {
      EXPECT_TRUE(std::isnan(p.z));
      EXPECT_EQ(g.frame.labels[i], -1);
      continue;
    }
    ++seen;
    object += g.frame.labels[i] == 1;
    EXPECT_NEAR(p.z * 1000.0, g.frame.depth_mm[i], 1e-3);
    const Eigen::Vector2d pixel = kinectCamera().project(p.getVector3fMap().cast<double>());
    EXPECT_NEAR(pixel.x(), double(i % 640), 1e-3);
    EXPECT_NEAR(pixel.y(), double(i / 640), 1e-3);
  }
  EXPECT_GT(seen, g.cloud->size() / 2);
  EXPECT_GT(object, 2000u);
}

TEST(OrganizedMesh, VertexIIsPixelIAndInvalidPixelsAreUnused) {
  const GeneratedFrame g = generatedFrame();
  const MeshArrays mesh = organizedMeshArrays(*g.cloud);
  ASSERT_EQ(mesh.numPoints(), std::int32_t(g.cloud->size()));
  EXPECT_GT(mesh.numFaces(), 100000);
  for (std::size_t i = 0; i < g.cloud->size(); ++i) {
    const auto& p = (*g.cloud)[i];
    if (std::isfinite(p.z))
      EXPECT_EQ(mesh.points[i], p.getVector3fMap()) << "pixel " << i;
    else
      EXPECT_EQ(mesh.points[i], Eigen::Vector3f::Zero()) << "pixel " << i;
  }
  for (const auto v : mesh.face_vertices) ASSERT_TRUE(std::isfinite((*g.cloud)[v].z));

  // A mask removes pixels; the colours survive in the PCL mesh.
  std::vector<std::uint8_t> valid(g.cloud->size(), 1);
  for (std::size_t i = 0; i < valid.size(); i += 3) valid[i] = 0;
  const pcl::PolygonMesh masked = organizedPolygonMesh(*g.cloud, valid);
  ASSERT_EQ(masked.cloud.width * masked.cloud.height, g.cloud->size());
  bool has_rgb = false;
  for (const auto& field : masked.cloud.fields) has_rgb = has_rgb || field.name == "rgba";
  EXPECT_TRUE(has_rgb);
  for (const auto& polygon : masked.polygons)
    for (const auto v : polygon.vertices) ASSERT_TRUE(valid[v]) << "pixel " << v;
}

TEST(OrganizedMesh, UnorganizedCloudsAndBadMasksAreErrors) {
  pcl::PointCloud<pcl::PointXYZ> line;
  for (int i = 0; i < 10; ++i) line.push_back({float(i), 0.0f, 1.0f});
  try {
    organizedMeshArrays(line);
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("not organized"), std::string::npos);
  }
  pcl::PointCloud<pcl::PointXYZ> frame(4, 3, pcl::PointXYZ(0, 0, 1));
  EXPECT_THROW(organizedMeshArrays(frame, std::vector<std::uint8_t>(5, 1)), Error);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZ> empty(4, 3, pcl::PointXYZ(nan, nan, nan));
  EXPECT_THROW(organizedMeshArrays(empty), Error);
}

TEST(OrganizedMesh, AGeneratedFrameGivesItsObjectFromAPixelBox) {
  const GeneratedFrame g = generatedFrame();
  std::vector<std::uint8_t> truth(g.cloud->size());
  for (std::size_t i = 0; i < truth.size(); ++i) truth[i] = g.frame.labels[i] == 1;
  // The user's box, in the frame's pixels, with the default camera: the frame is in its
  // camera's coordinates.
  const BoxPrompt box = pixelBox(kinectCamera(), g.scene.objects[0].loose_box.rect);

  auto mesh = std::make_shared<pcl::PolygonMesh>(organizedPolygonMesh(*g.cloud));
  GrabCut3DMesh by_mesh;
  by_mesh.setInputMesh(mesh);
  by_mesh.setBoxes({box});
  pcl::PointIndices faces;
  by_mesh.segment(faces);
  const std::vector<std::uint8_t> points =
      vertexMaskFromFaces(meshArraysFromPolygonMesh(*mesh), by_mesh.getResult().labels);
  const double mesh_iou = scoreBinary(points, truth).iou();
  EXPECT_GE(mesh_iou, 0.9);

  GrabCut3DCloud<pcl::PointXYZRGBA> by_cloud;
  by_cloud.setInputCloud(g.cloud);
  by_cloud.setBoxes({box});
  pcl::PointIndices found;
  by_cloud.segment(found);
  std::vector<std::uint8_t> predicted(truth.size(), 0);
  for (const auto i : found.indices) predicted[i] = 1;
  const double cloud_iou = scoreBinary(predicted, truth).iou();
  EXPECT_GE(cloud_iou, 0.9);
  std::cout << "generated frame, object 1 (" << g.scene.objects[0].shape << "): IoU mesh "
            << mesh_iou << ", cloud " << cloud_iou << "\n";
}

TEST(OrganizedMesh, TheFrameColoursReachTheGraphsOfBothPaths) {
  const GeneratedFrame g = generatedFrame();
  auto colourOf = [&](std::size_t pixel) -> Eigen::Vector3f {
    const auto& p = (*g.cloud)[pixel];
    return Eigen::Vector3f(p.r, p.g, p.b) / 255.0f;
  };
  // The mesh path: a face's colour is the mean of its pixels'.
  auto mesh = std::make_shared<pcl::PolygonMesh>(organizedPolygonMesh(*g.cloud));
  GrabCut3DMesh by_mesh;
  by_mesh.setInputMesh(mesh);
  const auto graph = by_mesh.getGraph();
  ASSERT_EQ(graph->colours.size(), mesh->polygons.size());
  for (std::size_t f = 0; f < mesh->polygons.size(); f += 97) {
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (const auto v : mesh->polygons[f].vertices) mean += colourOf(v);
    mean /= float(mesh->polygons[f].vertices.size());
    EXPECT_LT((graph->colours[f] - mean).norm(), 1e-6) << "face " << f;
  }
  // The cloud path (a sample of the pixels): a node's colour is its point's.
  pcl::Indices sample;
  for (std::size_t i = 0; i < g.cloud->size(); i += 50)
    if (std::isfinite((*g.cloud)[i].z)) sample.push_back(pcl::index_t(i));
  const CloudGraph nodes = buildCloudGraph(*g.cloud, &sample);
  ASSERT_GT(nodes.point_of_node.size(), 1000u);
  ASSERT_EQ(nodes.graph.colours.size(), nodes.point_of_node.size());
  for (std::size_t k = 0; k < nodes.point_of_node.size(); ++k)
    ASSERT_EQ(nodes.graph.colours[k], colourOf(nodes.point_of_node[k])) << "node " << k;
  // XYZ clouds have none.
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::copyPointCloud(*g.cloud, xyz);
  EXPECT_TRUE(buildCloudGraph(xyz, nullptr, &sample).graph.colours.empty());
}

}  // namespace
}  // namespace grabcut3d
