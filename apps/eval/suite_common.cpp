#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/mesh/mesh_colours.h"
#include "suites.h"

namespace grabcut3d::eval {

void finishScene(Scene& scene, const std::vector<Eigen::Vector3f>& vertex_colours) {
  SurfaceGraph graph = buildFaceGraph(scene.mesh);
  graph.colours = faceColours(viewOfMeshArrays(scene.mesh), vertex_colours);
  scene.graph = std::make_shared<const SurfaceGraph>(std::move(graph));
  scene.points.resize(scene.mesh.points.size());
  for (std::size_t i = 0; i < scene.points.size(); ++i)
    scene.points[i] = scene.mesh.points[i].cast<double>();
  if (scene.valid_points.empty()) scene.valid_points.assign(scene.points.size(), 1);
}

Eigen::Vector3d meanOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / double(points.size()));
}

}  // namespace grabcut3d::eval
