// The algorithm alone (grabcut3d::algorithm: Eigen, no PCL or VTK): a box around a bump on a
// flat grid, seen from above, extracts the bump.
#include <cmath>
#include <iostream>

#include <grabcut3d/algorithm/mesh_graph.h>
#include <grabcut3d/algorithm/segmentation.h>

int main() {
  grabcut3d::MeshArrays mesh;
  const int n = 40;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const double r = std::hypot(x - n / 2.0, y - n / 2.0);
      mesh.points.emplace_back(x, y, r < 8 ? 4.0f : 0.0f);  // a plateau of radius 8
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int v = y * (n + 1) + x;
      mesh.addFace({v, v + 1, v + n + 2});
      mesh.addFace({v, v + n + 2, v + n + 1});
    }
  const grabcut3d::SurfaceGraph graph = grabcut3d::buildFaceGraph(mesh);
  grabcut3d::BoxPrompt box;
  box.camera.width = box.camera.height = n;
  box.camera.fx = box.camera.fy = 100.0;
  box.camera.cx = box.camera.cy = n / 2.0;
  box.camera.world_to_camera << 1, 0, 0, -n / 2.0, 0, -1, 0, n / 2.0, 0, 0, -1, 100, 0, 0, 0, 1;
  box.rect = {8.0, 8.0, 32.0, 32.0};
  const grabcut3d::SegmentationResult result = grabcut3d::segmentSurface(graph, {box});
  std::int64_t on_plateau = 0;
  for (std::int32_t f = 0; f < graph.numNodes(); ++f)
    on_plateau += result.labels[f] && graph.positions[f].z() > 3.9;
  std::cout << "object faces: " << result.object_nodes << " (" << on_plateau
            << " on the plateau) of " << result.initial_foreground << " in the box\n";
  return on_plateau > 0 && 2 * on_plateau > result.object_nodes ? 0 : 1;
}
