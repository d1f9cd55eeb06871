#include <mutex>

#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/cloud/organized_frame.h"
#include "methods.h"

namespace grabcut3d::eval {

Method boxOnly() {
  return [](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    return Prediction{insideAllFrusta(scene.graph->positions, boxes), {}};
  };
}

namespace {

bool sameCamera(const PinholeCamera& p, const PinholeCamera& q) {
  return p.width == q.width && p.height == q.height && p.fx == q.fx && p.fy == q.fy &&
         p.cx == q.cx && p.cy == q.cy && p.world_to_camera == q.world_to_camera;
}

}  // namespace

Method grabcut3dMethod(const Parameters& parameters) {
  // One box in the sensor's camera on an organized frame (OSD's box, tight and depth prompts):
  // the organized-frame path, whose labels are the whole graph's (tests/cloud's
  // OrganizedFrame tests) at the cost of the box's pixels. Its buffers serve every frame.
  struct Frames {
    std::mutex mutex;
    OrganizedFrameSegmenter segmenter;
  };
  auto frames = std::make_shared<Frames>();
  frames->segmenter.setParameters(parameters);
  return [parameters, frames](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    if (scene.organized && boxes.size() == 1 &&
        sameCamera(boxes.front().camera,
                   kinectCamera(int(scene.organized->width), int(scene.organized->height)))) {
      const std::lock_guard<std::mutex> lock(frames->mutex);
      return Prediction{
          {}, frames->segmenter.segment(*scene.organized, boxes.front(), scene.valid_points).mask};
    }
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
