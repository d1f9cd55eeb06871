#include "grabcut3d/algorithm/click_prompt.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/geodesic.h"

namespace grabcut3d {


void validateClick(const Click& click, std::size_t index) {
  const std::string where = "click " + std::to_string(index) + ": ";
  validateCamera(click.camera, where);
  if (!click.pixel.allFinite()) throw Error(where + "pixel has a non-finite coordinate");
  if (click.pixel.x() < 0 || click.pixel.y() < 0 || click.pixel.x() > click.camera.width ||
      click.pixel.y() > click.camera.height) {
    throw Error(where + "pixel (" + std::to_string(click.pixel.x()) + ", " +
                std::to_string(click.pixel.y()) + ") lies outside the " +
                std::to_string(click.camera.width) + " x " + std::to_string(click.camera.height) +
                " image");
  }
}

std::vector<std::int8_t> clickConstraints(const SurfaceGraph& graph,
                                          const std::vector<ClickSeed>& seeds, double radius,
                                          const std::vector<std::uint8_t>& crossable) {
  std::vector<std::int8_t> label(static_cast<std::size_t>(graph.numNodes()), -1);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (seeds[s].node < 0 || seeds[s].node >= graph.numNodes()) {
      throw Error("click " + std::to_string(s) + ": node " + std::to_string(seeds[s].node) +
                  " is not a node of the graph (" + std::to_string(graph.numNodes()) + " nodes)");
    }
  }
  for (const ClickSeed& seed : seeds)
    for (std::int32_t i : geodesicDisc(graph, seed.node, radius, crossable))
      label[i] = seed.object ? 1 : 0;
  for (const ClickSeed& seed : seeds) label[seed.node] = seed.object ? 1 : 0;
  return label;
}

}  // namespace grabcut3d
