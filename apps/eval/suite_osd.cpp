#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <pcl/io/pcd_io.h>
#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/organized_mesh.h"
#include "grabcut3d/evaluation/prompt_protocol.h"
#include "grabcut3d/io/mesh_io.h"
#include "suites.h"

namespace grabcut3d::eval {
namespace {

std::vector<Case> loadFrame(const std::string& path) {
  requireReadableFile(path);
  pcl::PointCloud<pcl::PointXYZRGBL> labelled;
  if (pcl::io::loadPCDFile(path, labelled) != 0) throw Error(path + ": not a readable PCD file");
  if (labelled.width != 640 || labelled.height != 480)
    throw Error(path + ": not an organized 640 x 480 cloud (" + std::to_string(labelled.width) +
                " x " + std::to_string(labelled.height) + ")");
  auto scene = std::make_shared<Scene>();
  scene->name = std::filesystem::path(path).stem().string();
  scene->split = scene->name.rfind("learn", 0) == 0 ? "learn" : "test";
  scene->score_points = true;
  scene->organized = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  pcl::copyPointCloud(labelled, *scene->organized);
  const std::size_t n = labelled.size();
  std::vector<int> object_of(n, 0);  // k >= 1 for object k, 0 otherwise
  scene->valid_points.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = labelled[i];
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    scene->valid_points[i] = finite && p.label != 0;
    if (scene->valid_points[i] && p.label / 10 >= 2) object_of[i] = int(p.label / 10) - 1;
  }

  try {
    scene->mesh = organizedMeshArrays(*scene->organized, scene->valid_points);
  } catch (const Error& error) {
    throw Error(path + ": " + error.what());
  }
  // The frame's colours, for the colour term (Parameters::Colour::weight).
  std::vector<Eigen::Vector3f> colours(n);
  for (std::size_t i = 0; i < n; ++i)
    colours[i] = Eigen::Vector3f(labelled[i].r, labelled[i].g, labelled[i].b) / 255.0f;
  finishScene(*scene, colours);

  std::map<int, std::vector<std::size_t>> objects;
  for (std::size_t i = 0; i < n; ++i)
    if (object_of[i] > 0) objects[object_of[i]].push_back(i);
  const PinholeCamera sensor = kinectCamera(640, 480);  // fx = fy = 525, identity pose
  std::vector<Case> cases;
  for (const auto& [k, pixels] : objects) {
    Case c;
    c.scene = scene;
    c.object = std::to_string(k);
    c.truth.assign(n, 0);
    std::vector<Eigen::Vector3d> points;
    int u_min = 640, u_max = -1, v_min = 480, v_max = -1;
    double z_min = INFINITY, z_max = -INFINITY;
    for (std::size_t i : pixels) {
      c.truth[i] = 1;
      points.push_back(scene->points[i]);
      const int u = int(i % 640), v = int(i / 640);
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      v_min = std::min(v_min, v), v_max = std::max(v_max, v);
      z_min = std::min(z_min, scene->points[i].z()), z_max = std::max(z_max, scene->points[i].z());
    }
    // The bounding rectangle of the object's pixels, enlarged by 15% of its size on each side.
    BoxPrompt tight;
    tight.camera = sensor;
    tight.rect = {double(u_min), double(v_min), double(u_max), double(v_max)};
    BoxPrompt box = boxAroundPixels(sensor, u_min, v_min, u_max, v_max, 0.15);
    c.box = {box};
    c.tight = {tight};
    BoxPrompt depth = box;
    const double dz = z_max - z_min;
    depth.depth = std::make_pair(std::max(0.0, z_min - 0.15 * dz), z_max + 0.15 * dz);
    c.depth = {depth};
    // Second view: a virtual camera turned by 60 degrees about the sensor's vertical (-y)
    // through the object's centroid, box = the object's points enlarged by 15%.
    const Eigen::Vector3d target = meanOf(points);
    const Eigen::Vector3d eye =
        target + Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitY()) * (-target);
    c.two_views = {
        box, boxAroundPoints(lookAtCamera(eye, target, -Eigen::Vector3d::UnitY()), points, 0.15)};
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace

void loadOsdSuite(const std::string& folder, const SceneCallback& each) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder)) throw Error(folder + ": no such folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".pcd") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(folder + ": no .pcd file");
  for (const auto& file : files) {
    std::vector<Case> cases = loadFrame(file);
    each(cases);
  }
}

}  // namespace grabcut3d::eval
