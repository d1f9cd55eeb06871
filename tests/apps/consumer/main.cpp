// Extracts an object of a generated scene through the installed libraries. Built twice: with
// GRABCUT3D_OLD_NAMES as code written before the modules were split (grabcut3d::core and the
// old header names), and without, one target per module and grabcut3d/<module>/<unit>.h.
#include <iostream>

#ifdef GRABCUT3D_OLD_NAMES
#include <grabcut3d/grabcut3d_mesh.h>
#include <grabcut3d/io.h>
#include <grabcut3d/prompt_io.h>
#else
#include <grabcut3d/mesh/grabcut3d_mesh.h>
#endif
#include <grabcut3d/mesh/mesh_conversion.h>
#include <grabcut3d/synthetic/synthetic_scene.h>

int main() {
  grabcut3d::SyntheticSceneSpec spec;
  spec.target_faces = 20000;
  const grabcut3d::SyntheticScene scene = grabcut3d::generateSyntheticScene(spec);
  auto mesh = std::make_shared<pcl::PolygonMesh>(grabcut3d::polygonMeshFromArrays(scene.mesh));
  grabcut3d::GrabCut3DMesh grabcut;
  grabcut.setInputMesh(mesh);
  grabcut.setBoxes({scene.objects[0].loose_box});
  pcl::PointIndices faces;
  grabcut.segment(faces);
  std::size_t correct = 0;
  for (int f : faces.indices) correct += scene.face_labels[f] == scene.objects[0].label;
  std::cout << "object faces: " << faces.indices.size() << " (" << correct << " of them on the "
            << scene.objects[0].shape << ") of " << grabcut.getResult().initial_foreground
            << " in the box\n";
  return correct > 0 && 2 * correct > faces.indices.size() ? 0 : 1;
}
