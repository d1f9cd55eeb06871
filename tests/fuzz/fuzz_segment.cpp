// Fuzz target: the whole segment path on small meshes built from the fuzzer's bytes. The bytes
// give a vertex count, float coordinates (NaN and infinity included) and polygons of any size
// with any indices; a fixed camera looks down at the unit square. The library must either
// segment or throw grabcut3d::Error, and a result must be one label per face.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"

namespace {

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return position_ >= size_; }
  std::uint8_t byte() { return empty() ? 0 : data_[position_++]; }
  float number() {
    float value = 0;
    if (size_ - position_ >= sizeof value) {
      std::memcpy(&value, data_ + position_, sizeof value);
      position_ += sizeof value;
    } else {
      position_ = size_;
    }
    return value;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, position_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader reader(data, size);
  grabcut3d::MeshArrays mesh;
  const int num_points = reader.byte() % 64;
  for (int v = 0; v < num_points; ++v) {
    const float x = reader.number(), y = reader.number(), z = reader.number();
    mesh.points.emplace_back(x, y, z);
  }
  while (!reader.empty() && mesh.numFaces() < 256) {
    const int corners = reader.byte() % 7;  // 0..6: too few corners must be rejected too
    for (int k = 0; k < corners; ++k) {
      // Mostly valid indices, sometimes out of range.
      const std::uint8_t raw = reader.byte();
      mesh.face_vertices.push_back(raw < 250 && num_points > 0 ? raw % num_points : raw - 252);
    }
    mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_vertices.size()));
  }
  grabcut3d::BoxPrompt box;
  box.camera.world_to_camera << 1, 0, 0, -0.5, 0, -1, 0, 0.5, 0, 0, -1, 2, 0, 0, 0, 1;
  box.rect = {100, 20, 540, 460};
  try {
    auto graph = std::make_shared<const grabcut3d::SurfaceGraph>(grabcut3d::buildFaceGraph(mesh));
    grabcut3d::checkSurfaceGraph(*graph);
    grabcut3d::Parameters parameters;
    parameters.max_iterations = 3;
    const auto result =
        grabcut3d::GrabCutSolver(graph, parameters).segment(grabcut3d::Prompt::ofBoxes({box}));
    if (result.labels.size() != static_cast<std::size_t>(mesh.numFaces())) __builtin_trap();
  } catch (const grabcut3d::Error&) {
  }
  return 0;
}
