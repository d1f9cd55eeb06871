#include "grabcut3d/algorithm/colour_term.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "grabcut3d/algorithm/colour_model.h"
#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

ColourTerm computeColourTerm(const SurfaceGraph& graph, const NodeMask& foreground,
                             const NodeMask& rest_samples, const Parameters& parameters) {
  const std::size_t n = static_cast<std::size_t>(graph.numNodes());
  ColourTerm term;
  if (parameters.colour.weight <= 0.0 || graph.colours.empty()) return term;
  if (graph.colours.size() != n)
    throw Error("colour term: the graph has " + std::to_string(graph.colours.size()) +
                " colours for " + std::to_string(n) + " nodes");
  if (foreground.size() != n || rest_samples.size() != n)
    throw Error("colour term: the foreground or the rest's sample mask does not match the graph");
  std::vector<double> object_weight(n, 0.0), rest_weight(n, 0.0);
  bool any_object = false, any_rest = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (foreground[i]) {
      object_weight[i] = 1.0, any_object = true;
    } else if (rest_samples[i]) {
      rest_weight[i] = 1.0, any_rest = true;
    }
  }
  if (!any_object || !any_rest) return term;
  const ColourModel object =
      ColourModel::fit(graph.colours, object_weight, parameters.colour.components);
  const ColourModel rest =
      ColourModel::fit(graph.colours, rest_weight, parameters.colour.components);
  term.object_cost.assign(n, 0.0);
  term.background_cost.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!foreground[i]) continue;
    const double ratio = object.negativeLogLikelihood(graph.colours[i]) -
                         rest.negativeLogLikelihood(graph.colours[i]);
    // P = 1 / (1 + e^ratio), without overflow for large |ratio|.
    const double p =
        ratio > 0 ? std::exp(-ratio) / (1.0 + std::exp(-ratio)) : 1.0 / (1.0 + std::exp(ratio));
    term.object_cost[i] = parameters.colour.weight * (1.0 - p);
    term.background_cost[i] = parameters.colour.weight * p;
  }
  return term;
}

std::vector<std::uint8_t> colourSampleRegion(const SurfaceGraph& graph,
                                             const NodeMask& box_foreground) {
  std::vector<std::uint8_t> region = box_foreground;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    if (!box_foreground[i]) continue;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      region[graph.neighbors[k]] = 1;
  }
  return region;
}

}  // namespace grabcut3d
