// Extracts the raised block of a small terrain through the installed library.
#include <iostream>

#include <grabcut3d/grabcut3d_mesh.h>
#include <grabcut3d/mesh_conversion.h>

int main() {
  grabcut3d::MeshArrays arrays;
  const int n = 12;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const bool raised = x >= 5 && x <= 7 && y >= 5 && y <= 7;
      arrays.points.emplace_back(0.1f * x, 0.1f * y, raised ? 0.2f : 0.0f);
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x;
      arrays.addFace({a, a + 1, a + n + 2});
      arrays.addFace({a, a + n + 2, a + n + 1});
    }
  auto mesh = std::make_shared<pcl::PolygonMesh>(grabcut3d::polygonMeshFromArrays(arrays));
  grabcut3d::BoxPrompt box;  // looking down from 2 m above the centre
  box.camera.world_to_camera << 1, 0, 0, -0.6, 0, -1, 0, 0.6, 0, 0, -1, 2, 0, 0, 0, 1;
  box.rect = {319.5 - 60, 239.5 - 60, 319.5 + 60, 239.5 + 60};
  grabcut3d::GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  grabcut.setBoxes({box});
  pcl::PointIndices faces;
  grabcut.segment(faces);
  std::cout << "object faces: " << faces.indices.size() << " of "
            << grabcut.getResult().initial_foreground << " in the box\n";
  return faces.indices.empty() ? 1 : 0;
}
