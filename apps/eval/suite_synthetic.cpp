#include <filesystem>
#include <fstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/prompt_protocol.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/prompt_io.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "suites.h"

namespace grabcut3d::eval {
namespace {

std::vector<Case> loadScene(const std::filesystem::path& folder) {
  const std::string manifest_path = (folder / "scene.json").string();
  std::ifstream in(manifest_path);
  nlohmann::json manifest;
  try {
    in >> manifest;
  } catch (const std::exception& e) {
    throw Error(manifest_path + ": not valid JSON (" + e.what() + ")");
  }
  if (!manifest.contains("objects") || !manifest.contains("spec"))
    throw Error(manifest_path + ": no \"objects\" or \"spec\"");
  auto scene = std::make_shared<Scene>();
  scene->name = folder.filename().string();
  const auto seed = manifest["spec"].value("seed", 1);
  scene->split = seed % 2 == 1 ? "learn" : "test";
  scene->mesh = meshArraysFromPolygonMesh(loadMesh((folder / "scene.ply").string()));
  finishScene(*scene);
  const std::vector<std::int32_t> labels =
      readLabels((folder / "scene.truth.txt").string(), scene->mesh.numFaces());

  std::vector<Case> cases;
  for (const auto& object : manifest["objects"]) {
    const int label = object.at("label").get<int>();
    Case c;
    c.scene = scene;
    c.object = std::to_string(label);
    c.box = readPrompt((folder / object.at("prompt").get<std::string>()).string());
    c.tight = readPrompt((folder / object.at("tight_prompt").get<std::string>()).string());
    c.truth.resize(labels.size());
    std::vector<Eigen::Vector3d> centroids;
    for (std::size_t f = 0; f < labels.size(); ++f) {
      c.truth[f] = labels[f] == label;
      if (c.truth[f]) centroids.push_back(scene->graph->positions[f]);
    }
    if (centroids.empty()) throw Error(manifest_path + ": object " + c.object + " has no face");
    // Second view: the first camera turned by 90 degrees about the vertical through the
    // object's centroid.
    const Eigen::Vector3d target = meanOf(centroids);
    const Eigen::Vector3d eye = c.box.front().camera.centre();
    const Eigen::Vector3d turned =
        target + Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) * (eye - target);
    c.two_views = {
        c.box.front(),
        boxAroundPoints(lookAtCamera(turned, target, Eigen::Vector3d::UnitZ()), centroids, 0.15)};
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace

void loadSyntheticSuite(const std::string& folder, const SceneCallback& each) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder)) throw Error(folder + ": no such folder");
  std::vector<fs::path> scenes;
  if (fs::exists(fs::path(folder) / "scene.json")) scenes.push_back(folder);
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_directory() && fs::exists(entry.path() / "scene.json"))
      scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  if (scenes.empty())
    throw Error(folder +
                ": no scene.json in it or its subfolders (make scenes with grabcut3d "
                "generate)");
  for (const auto& path : scenes) {
    std::vector<Case> cases = loadScene(path);
    each(cases);
  }
}

}  // namespace grabcut3d::eval
