#include "grabcut3d/algorithm/segmentation.h"

#include <string>

#include "grabcut3d/algorithm/box_edge_prior.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/flow_network.h"
#include "grabcut3d/algorithm/geodesic.h"
#include "grabcut3d/algorithm/refinement_guard.h"
#include "grabcut3d/algorithm/visibility.h"

namespace grabcut3d {

double segmentationEnergy(const SurfaceGraph& graph, const EdgeWeights& weights,
                          const DataTerm& data, const NodeMask& foreground, const NodeMask& labels,
                          const Parameters& parameters, const ColourTerm& colour) {
  double data_energy = 0.0, smoothness_energy = 0.0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    if (foreground[i] && !labels[i]) data_energy += data.background_cost[i];
    if (foreground[i] && colour.active())
      data_energy += labels[i] ? colour.object_cost[i] : colour.background_cost[i];
    if (foreground[i] && labels[i] && !data.object_cost.empty()) data_energy += data.object_cost[i];
    if (!foreground[i] && labels[i]) data_energy += parameters.energy.hard_background_cost;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      if (i < j && labels[i] != labels[j]) smoothness_energy += weights.smoothness[k];
    }
  }
  return data_energy + parameters.energy.gamma * smoothness_energy;
}

GrabCutSolver::GrabCutSolver(std::shared_ptr<const SurfaceGraph> graph,
                             const Parameters& parameters)
    : graph_(std::move(graph)), parameters_(parameters) {
  if (!graph_) throw Error("GrabCutSolver: no graph given");
  validateParameters(parameters_);
}

GrabCutSolver::~GrabCutSolver() = default;

namespace {

// The nodes the boxes frame: F of the prompt (given, or the nodes inside every box's frustum)
// and, with a depth reach, the part of it near the surface the boxes' cameras see.
struct BoxForeground {
  NodeMask frustum;     // F before the depth reach: the surface the boxes' cameras see through
  NodeMask foreground;  // F the cut starts from
};

BoxForeground boxForeground(const SurfaceGraph& graph, const Prompt& prompt,
                            const Parameters::Frustum& frustum, StageTimer& timer) {
  for (std::size_t b = 0; b < prompt.boxes.size(); ++b) validateBoxPrompt(prompt.boxes[b], b);
  BoxForeground region;
  if (!prompt.initial_foreground) {
    auto timing = timer.stage("frustum");
    region.frustum = insideAllFrusta(graph.positions, prompt.boxes);
  } else {
    region.frustum = *prompt.initial_foreground;
    if (region.frustum.size() != static_cast<std::size_t>(graph.numNodes())) {
      throw Error("segment: the initial foreground has " + std::to_string(region.frustum.size()) +
                  " entries for " + std::to_string(graph.numNodes()) + " nodes");
    }
  }
  region.foreground = region.frustum;
  if (prompt.boxes.empty()) return region;
  if (frustum.depth_reach > 0.0) {
    auto timing = timer.stage("frustum");
    region.foreground =
        withinDepthReach(graph.positions, region.foreground, prompt.boxes, frustum.depth_reach);
  }
  if (frustum.hidden_reach > 0.0) {
    auto timing = timer.stage("frustum");
    // Hidden as the guard and the component filter count it: 4 links behind the seen surface.
    const double thickness = 4.0 * medianLinkLength(graph, region.foreground);
    region.foreground = withinHiddenReach(graph.positions, region.foreground, prompt.boxes,
                                          frustum.hidden_reach, thickness);
  }
  return region;
}

}  // namespace

SegmentationResult GrabCutSolver::segment(const Prompt& prompt) const {
  const SurfaceGraph& graph = *graph_;
  SegmentationResult result;
  StageTimer timer(result.timings, &listener_, &cancel_);
  const BoxForeground box_region = boxForeground(graph, prompt, parameters_.frustum, timer);
  const NodeMask& box_foreground = box_region.foreground;
  result.initial_foreground = countSet(box_foreground);
  Parameters p = parameters_;
  p.energy.gamma = effectiveGamma(parameters_.energy, result.initial_foreground);
  result.gamma = p.energy.gamma;
  double link_length = 0.0;  // the surface's sampling distance: the unit of discs and bridges
  {
    auto timing = timer.stage("weights");
    result.weights = computeEdgeWeights(graph, p, box_foreground);
    if (p.component_filter.enabled || !prompt.clicks.empty() || p.guard.visible_span)
      link_length = medianLinkLength(graph, box_foreground);
  }
  // The stages, built once: the click constraints, the box-edge prior, the component filter
  // and its visibility factors, the colour term's samples of the rest.
  ClickConstraints clicks;
  if (!prompt.clicks.empty()) {
    auto timing = timer.stage("clicks");
    clicks = ClickConstraints(graph, result.weights, prompt.clicks, link_length, p.clicks);
  }
  NodeMask foreground = clicks.constrain(box_foreground);
  auto build_timing = timer.stage("graph_build");
  FlowNetwork network(graph, result.weights, foreground, p.energy, p.max_flow);
  network.setCancelToken(cancel_);
  const BoxEdgePrior box_edge_prior(graph, result.weights, clicks.withObjectDiscs(box_foreground),
                                    prompt.boxes, p.box_edge, clicks.objectNodes());
  // What each box's camera sees of F, for the hidden parts' weight and the guard's spans alike.
  const bool weigh_hidden =
      p.component_filter.enabled && p.component_filter.hidden_part_weight < 1.0;
  const bool guard_sees = p.guard.visible_span && link_length > 0.0;
  const std::vector<NodeMask> seen_in_each_box =
      weigh_hidden || guard_sees
          ? visibleInEachBox(graph.positions, box_foreground, prompt.boxes, 4.0 * link_length)
          : std::vector<NodeMask>();
  const ComponentFilter component_filter(
      graph, p.component_filter, link_length,
      weigh_hidden ? visibilityFactors(seen_in_each_box, p.component_filter.hidden_part_weight)
                   : std::vector<double>(),
      clicks.objectNodes(),
      p.component_filter.enabled && p.component_filter.occlusion_margin_links > 0.0 &&
              link_length > 0.0
          ? OcclusionJoin(graph.positions, box_region.frustum, prompt.boxes,
                          p.component_filter.occlusion_margin_links * link_length,
                          p.component_filter.occlusion_continuity_links * link_length)
          : OcclusionJoin());
  const bool use_colour = p.colour.weight > 0.0 && !graph.colours.empty();
  const NodeMask colour_samples =
      use_colour ? colourSampleRegion(graph, box_foreground) : NodeMask();
  build_timing.stop();

  // The refinement: data term -> capacities -> solve -> prior -> filter -> constraints, until
  // the labels stop changing, the cap, or an iteration that collapses the object.
  const std::vector<NodeMask> all_seen;
  RefinementGuard guard(graph.positions, box_foreground, prompt.boxes, p.guard,
                        guard_sees ? seen_in_each_box : all_seen);
  DataTerm data;
  ColourTerm colour;
  NodeMask labels;  // after the loop: the F of the last data term
  while (result.iterations < p.max_iterations) {
    auto data_timing = timer.stage("data_term");
    data = computeDataTerm(graph, result.weights, foreground, p, cancel_);
    clicks.addBackgroundEvidence(graph, result.weights, foreground, data);
    colour = use_colour ? computeColourTerm(graph, foreground, colour_samples, p) : ColourTerm();
    result.colour_active = result.colour_active || colour.active();
    network.setCapacities(data, colour, foreground, clicks.perNode());
    network.setWarmStart(data);
    data_timing.stop();
    {
      auto solve_timing = timer.stage("max_flow");
      network.solve();
      labels = network.labels();
    }
    ++result.iterations;
    bool last = result.iterations == p.max_iterations;
    {
      auto filter_timing = timer.stage("component_filter");
      labels = box_edge_prior.apply(std::move(labels));
      // Filtered once at the end: the refinement's fixed point comes before the filter.
      const bool fixed_point = p.component_filter.after_refinement && labels == foreground;
      last = last || fixed_point;
      if (!p.component_filter.after_refinement || last)
        labels = component_filter.apply(labels, data, colour);
      clicks.apply(labels);
      result.converged = fixed_point || labels == foreground;
    }
    if (!guard.accept(labels, result.iterations)) {
      result.refused_iteration = result.iterations;
      labels = foreground;
      break;
    }
    result.energy = segmentationEnergy(graph, result.weights, data, foreground, labels, p, colour);
    result.energy_per_iteration.push_back(result.energy);
    std::swap(foreground, labels);
    // Labels never reach beyond F, so no later iteration covers more of the box.
    if (last || result.converged || guard.boxLeftUncovered()) break;
  }
  // The box's region is the answer only when the first cut left the box uncovered: the
  // refinement stopped there, so the region is weighed by its own data term.
  NodeMask answer = guard.settle(std::move(foreground), [&] {
    NodeMask region = component_filter.active()
                          ? component_filter.apply(box_foreground, data, colour)
                          : box_foreground;
    clicks.apply(region);
    return region;
  });
  result.fallback = guard.reason();
  if (result.fallback.rfind("empty: ", 0) == 0) {
    result.energy = segmentationEnergy(graph, result.weights, data, labels, answer, p, colour);
  }
  foreground = std::move(answer);
  result.labels = std::move(foreground);
  result.object_nodes = countSet(result.labels);
  return result;
}

SegmentationResult segmentSurface(const SurfaceGraph& graph, const std::vector<BoxPrompt>& boxes,
                                  const Parameters& parameters) {
  // Non-owning: the caller's graph outlives this call.
  GrabCutSolver solver(std::shared_ptr<const SurfaceGraph>(&graph, [](const SurfaceGraph*) {}),
                       parameters);
  return solver.segment(Prompt::ofBoxes(boxes));
}

}  // namespace grabcut3d
