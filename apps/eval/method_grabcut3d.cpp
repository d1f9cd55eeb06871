#include "grabcut3d/algorithm/segmentation.h"
#include "methods.h"

namespace grabcut3d::eval {

Method boxOnly() {
  return [](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    return Prediction{insideAllFrusta(scene.graph->positions, boxes), {}};
  };
}

Method grabcut3dMethod(const Parameters& parameters) {
  return [parameters](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    const GrabCutSolver solver(scene.graph, parameters);
    return Prediction{solver.segment(Prompt::ofBoxes(boxes)).labels, {}};
  };
}

std::vector<std::int32_t> boxRegion(const Scene& scene, const std::vector<BoxPrompt>& boxes) {
  const std::vector<std::uint8_t> inside = insideAllFrusta(scene.points, boxes);
  std::vector<std::int32_t> region;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (inside[i] && scene.valid_points[i]) region.push_back(static_cast<std::int32_t>(i));
  return region;
}

}  // namespace grabcut3d::eval
