#include "grabcut3d/algorithm/segmentation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "grabcut3d/algorithm/box_edge_prior.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/max_flow.h"
#include "grabcut3d/algorithm/stopwatch.h"
#include "grabcut3d/algorithm/visibility.h"
#include "grabcut3d/algorithm/geodesic.h"

namespace grabcut3d {

namespace {

/// The s-t network of the cut: source = object, sink = rest. With hard background (K = inf)
/// only the initial foreground takes part; the links from it to B become sink capacity, since
/// B is fixed to 0. Faces that later leave F stay in the network, pinned to the sink.
class FlowNetwork {
 public:
  FlowNetwork(const SurfaceGraph& graph, const EdgeWeights& weights,
              const std::vector<std::uint8_t>& initial_foreground, const Parameters& parameters)
      : hard_background_(std::isinf(parameters.hard_background_cost)),
        background_cost_(parameters.hard_background_cost) {
    const std::int32_t n = graph.numNodes();
    flow_node_.assign(n, -1);
    for (std::int32_t i = 0; i < n; ++i) {
      if (!hard_background_ || initial_foreground[i]) {
        flow_node_[i] = static_cast<std::int32_t>(graph_node_.size());
        graph_node_.push_back(i);
      }
    }
    flow_.reset(static_cast<int>(graph_node_.size()));
    // Every refinement renormalises the whole data term, so the previous residual graph is a
    // poor start (measured: slower than a fresh, warm-started solve); the network is kept, the
    // flow restarts.
    flow_.setReuse(false);
    boundary_capacity_.assign(graph_node_.size(), 0.0);
    std::size_t inner_links = 0;
    for (std::int32_t i : graph_node_) {
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
        inner_links += flow_node_[graph.neighbors[k]] >= 0;
    }
    flow_.reserveEdges(inner_links / 2);
    for (std::int32_t i : graph_node_) {
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const std::int32_t j = graph.neighbors[k];
        const double capacity = parameters.gamma * weights.smoothness[k];
        if (flow_node_[j] < 0) {
          boundary_capacity_[flow_node_[i]] += capacity;
        } else if (i < j) {
          flow_.addEdge(flow_node_[i], flow_node_[j], capacity, capacity);
        }
      }
    }
  }

  /// Terminal capacities for the data term of F: cutting source->f pays U(0) of F faces,
  /// cutting f->sink pays the label 1 (K on B, the links into fixed background on F). The
  /// colour term's two costs enter as their difference on one side (the same cut, less flow).
  /// Clicked nodes (`constraints`, empty or -1: free) are tied to their terminal by an infinite
  /// capacity: 1 to the source (they are in F), 0 to the sink.
  void setDataTerm(const DataTerm& data, const ColourTerm& colour,
                   const std::vector<std::uint8_t>& foreground,
                   const std::vector<std::int8_t>& constraints) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < graph_node_.size(); ++v) {
      const std::int32_t i = graph_node_[v];
      const std::int8_t forced = constraints.empty() ? -1 : constraints[i];
      if (forced == 1) {
        flow_.setTerminalCapacities(static_cast<int>(v), kInfinity, boundary_capacity_[v]);
      } else if (forced == 0) {
        flow_.setTerminalCapacities(static_cast<int>(v), 0.0, kInfinity);
      } else if (foreground[i]) {
        const double excess = colour.excess(i);
        const double object_cost = data.object_cost.empty() ? 0.0 : data.object_cost[i];
        flow_.setTerminalCapacities(static_cast<int>(v),
                                    data.background_cost[i] + std::max(excess, 0.0),
                                    boundary_capacity_[v] + object_cost + std::max(-excess, 0.0));
      } else {
        flow_.setTerminalCapacities(static_cast<int>(v), 0.0,
                                    background_cost_ + boundary_capacity_[v]);
      }
    }
  }

  /// Routes the source supply along the data term's shortest paths towards B before the first
  /// search: that is where the flow has to go, and it spares the solver long augmenting paths.
  void setWarmStart(const DataTerm& data) {
    std::vector<int> order, downhill(graph_node_.size(), -1);
    order.reserve(data.settle_order.size());
    for (auto i = data.settle_order.rbegin(); i != data.settle_order.rend(); ++i) {
      const std::int32_t v = flow_node_[*i], toward = data.toward_background[*i];
      if (v < 0) continue;
      order.push_back(v);
      if (toward >= 0) downhill[v] = flow_node_[toward];
    }
    flow_.setWarmStart(std::move(order), std::move(downhill));
  }

  double solve() { return flow_.solve(); }

  std::vector<std::uint8_t> labels() const {
    std::vector<std::uint8_t> labels(flow_node_.size(), 0);
    for (std::size_t v = 0; v < graph_node_.size(); ++v) {
      labels[graph_node_[v]] = flow_.isSourceSide(static_cast<int>(v)) ? 1 : 0;
    }
    return labels;
  }

 private:
  bool hard_background_;
  double background_cost_;
  std::vector<std::int32_t> flow_node_;   // per graph node, -1 when fixed to background
  std::vector<std::int32_t> graph_node_;  // per flow node
  std::vector<double> boundary_capacity_;
  MaxFlow flow_;
};

// Background clicks as evidence (Parameters::click_background_reach): a node of F at shortest
// path c (link lengths D) from a background-clicked disc, through F and the discs, costs
// exp(-c / (reach <g>)) to call object.
void addBackgroundClickEvidence(const SurfaceGraph& graph, const EdgeWeights& weights,
                                const std::vector<std::uint8_t>& foreground,
                                const std::vector<std::int8_t>& constraints, double reach_scale,
                                DataTerm& data) {
  if (constraints.empty() || !(reach_scale > 0.0) || !(data.mean_path_distance > 0.0)) return;
  const std::int32_t n = graph.numNodes();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::int32_t i = 0; i < n; ++i)
    if (constraints[i] == 0) distance[i] = 0.0, queue.emplace(0.0, i);
  if (queue.empty()) return;
  const double reach = reach_scale * data.mean_path_distance;
  data.object_cost.assign(n, 0.0);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    if (foreground[i]) data.object_cost[i] = std::exp(-d / reach);
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      const double through = d + weights.distance[k];
      // Beyond 20 reaches the evidence is below 1e-8: not worth the search.
      if ((foreground[j] || constraints[j] == 0) && through < distance[j] &&
          through < 20.0 * reach) {
        distance[j] = through;
        queue.emplace(through, j);
      }
    }
  }
}

std::int64_t countSet(const std::vector<std::uint8_t>& mask) {
  std::int64_t count = 0;
  for (std::uint8_t m : mask) count += m ? 1 : 0;
  return count;
}

}  // namespace

double segmentationEnergy(const SurfaceGraph& graph, const EdgeWeights& weights,
                          const DataTerm& data, const std::vector<std::uint8_t>& foreground,
                          const std::vector<std::uint8_t>& labels, const Parameters& parameters,
                          const ColourTerm& colour) {
  double data_energy = 0.0, smoothness_energy = 0.0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    if (foreground[i] && !labels[i]) data_energy += data.background_cost[i];
    if (foreground[i] && colour.active())
      data_energy += labels[i] ? colour.object_cost[i] : colour.background_cost[i];
    if (foreground[i] && labels[i] && !data.object_cost.empty()) data_energy += data.object_cost[i];
    if (!foreground[i] && labels[i]) data_energy += parameters.hard_background_cost;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      if (i < j && labels[i] != labels[j]) smoothness_energy += weights.smoothness[k];
    }
  }
  return data_energy + parameters.gamma * smoothness_energy;
}

GrabCutSolver::GrabCutSolver(std::shared_ptr<const SurfaceGraph> graph,
                             const Parameters& parameters)
    : graph_(std::move(graph)), parameters_(parameters) {
  if (!graph_) throw Error("GrabCutSolver: no graph given");
  validateParameters(parameters_);
}

GrabCutSolver::~GrabCutSolver() = default;

SegmentationResult GrabCutSolver::segment(const std::vector<BoxPrompt>& boxes) const {
  return segment(boxes, {});
}

SegmentationResult GrabCutSolver::segment(
    const std::vector<std::uint8_t>& initial_foreground) const {
  return segment(initial_foreground, {});
}

SegmentationResult GrabCutSolver::segment(const std::vector<std::uint8_t>& initial_foreground,
                                          const std::vector<BoxPrompt>& boxes) const {
  return segment(initial_foreground, boxes, {});
}

SegmentationResult GrabCutSolver::segment(const std::vector<BoxPrompt>& boxes,
                                          const std::vector<ClickSeed>& clicks) const {
  Stopwatch watch;
  const std::vector<std::uint8_t> inside = insideAllFrusta(graph_->positions, boxes);
  const double frustum_seconds = watch.lap();
  SegmentationResult result = segment(inside, boxes, clicks);
  result.timings.insert(result.timings.begin(), {"frustum", frustum_seconds});
  return result;
}

SegmentationResult GrabCutSolver::segment(const std::vector<std::uint8_t>& initial_foreground,
                                          const std::vector<BoxPrompt>& boxes,
                                          const std::vector<ClickSeed>& clicks) const {
  const SurfaceGraph& graph = *graph_;
  if (initial_foreground.size() != static_cast<std::size_t>(graph.numNodes())) {
    throw Error("segment: the initial foreground has " + std::to_string(initial_foreground.size()) +
                " entries for " + std::to_string(graph.numNodes()) + " nodes");
  }
  for (std::size_t b = 0; b < boxes.size(); ++b) validateBoxPrompt(boxes[b], b);
  SegmentationResult result;
  result.initial_foreground = countSet(initial_foreground);
  Stopwatch watch;
  // The box's F alone sets the normalisers and the sampling distance: clicks change neither.
  result.weights = computeEdgeWeights(graph, parameters_, initial_foreground);
  result.timings.emplace_back("weights", watch.lap());
  const double link_length = parameters_.keep_largest_component || !clicks.empty()
                                 ? medianLinkLength(graph, initial_foreground)
                                 : 0.0;
  // Clicks: their discs join F (object) or leave it (background), and stay tied to their label.
  std::vector<std::int8_t> constraints;
  std::vector<std::int32_t> object_clicks;
  std::vector<std::uint8_t> foreground = initial_foreground;
  if (!clicks.empty()) {
    std::vector<std::uint8_t> crossable(graph.neighbors.size());
    for (std::size_t k = 0; k < crossable.size(); ++k)
      crossable[k] = result.weights.distance[k] <= parameters_.click_disc_max_distance;
    constraints =
        clickConstraints(graph, clicks, parameters_.click_radius_links * link_length, crossable);
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      if (constraints[i] < 0) continue;
      foreground[i] = static_cast<std::uint8_t>(constraints[i]);
    }
    // The filter keeps the parts of the clicked faces themselves; a disc that spills over an
    // edge of the object onto a pocket of floor must not keep that pocket.
    for (const ClickSeed& seed : clicks)
      if (constraints[seed.node] == 1) object_clicks.push_back(seed.node);
    result.timings.emplace_back("clicks", watch.lap());
  }
  // The box-edge prior's "inside": the box and the object clicks' discs (a disc that pokes out
  // of the frustum is the user's object, not a surface the box cuts).
  std::vector<std::uint8_t> box_and_object_discs = initial_foreground;
  for (std::size_t i = 0; i < constraints.size(); ++i)
    if (constraints[i] == 1) box_and_object_discs[i] = 1;
  FlowNetwork network(graph, result.weights, foreground, parameters_);
  result.timings.emplace_back("graph_build", watch.lap());

  const double hole_bridge = parameters_.hole_bridge_links * link_length;
  // Parts are weighed by the data term's cost, the faces the box cameras cannot see less.
  std::vector<double> hidden_factor;
  if (parameters_.keep_largest_component && parameters_.hidden_part_weight < 1.0 &&
      !boxes.empty()) {
    const std::vector<std::uint8_t> visible =
        visibleInBoxes(graph.positions, initial_foreground, boxes, 4.0 * link_length);
    hidden_factor.resize(visible.size());
    for (std::size_t i = 0; i < visible.size(); ++i)
      hidden_factor[i] = visible[i] ? 1.0 : parameters_.hidden_part_weight;
  }
  // The rest's colour samples: F and its one-ring (colour_term.h).
  const bool use_colour = parameters_.colour_weight > 0.0 && !graph.colours.empty();
  const std::vector<std::uint8_t> colour_samples =
      use_colour ? colourSampleRegion(graph, initial_foreground) : std::vector<std::uint8_t>();
  std::vector<double> part_weight;
  double data_seconds = 0.0, flow_seconds = 0.0, filter_seconds = 0.0;
  while (result.iterations < parameters_.max_iterations) {
    DataTerm data = computeDataTerm(graph, result.weights, foreground, parameters_);
    addBackgroundClickEvidence(graph, result.weights, foreground, constraints,
                               parameters_.click_background_reach, data);
    const ColourTerm colour =
        use_colour ? computeColourTerm(graph, foreground, colour_samples, parameters_)
                   : ColourTerm();
    network.setDataTerm(data, colour, foreground, constraints);
    result.colour_active = result.colour_active || colour.active();
    network.setWarmStart(data);
    data_seconds += watch.lap();
    network.solve();
    std::vector<std::uint8_t> labels = network.labels();
    flow_seconds += watch.lap();
    if (parameters_.box_edge_max_distance > 0.0 && !boxes.empty()) {
      labels = dropSurfaceCrossingTheBox(graph, result.weights, box_and_object_discs, labels, boxes,
                                         parameters_.box_edge_max_distance,
                                         parameters_.box_edge_min_span, object_clicks);
    }
    if (parameters_.keep_largest_component) {
      part_weight = data.background_cost;
      for (std::int32_t i = 0; colour.active() && i < graph.numNodes(); ++i)
        part_weight[i] += std::max(colour.excess(i), 0.0);
      for (std::size_t i = 0; i < hidden_factor.size(); ++i) part_weight[i] *= hidden_factor[i];
      labels = keepLargestComponent(graph, labels, part_weight, hole_bridge, object_clicks);
    }
    // The cut gives the constrained nodes their labels (infinite capacities) and the filter
    // keeps the clicked nodes' parts; a disc node in a part the filter dropped gets it here.
    for (std::size_t i = 0; i < constraints.size(); ++i)
      if (constraints[i] >= 0) labels[i] = static_cast<std::uint8_t>(constraints[i]);
    filter_seconds += watch.lap();
    ++result.iterations;
    result.energy =
        segmentationEnergy(graph, result.weights, data, foreground, labels, parameters_, colour);
    result.energy_per_iteration.push_back(result.energy);
    result.converged = labels == foreground;
    foreground = std::move(labels);
    if (result.converged) break;
  }
  result.timings.emplace_back("data_term", data_seconds);
  result.timings.emplace_back("max_flow", flow_seconds);
  result.timings.emplace_back("component_filter", filter_seconds);
  result.labels = std::move(foreground);
  result.object_nodes = countSet(result.labels);
  return result;
}

SegmentationResult segmentSurface(const SurfaceGraph& graph, const std::vector<BoxPrompt>& boxes,
                                  const Parameters& parameters) {
  // Non-owning: the caller's graph outlives this call.
  GrabCutSolver solver(std::shared_ptr<const SurfaceGraph>(&graph, [](const SurfaceGraph*) {}),
                       parameters);
  return solver.segment(boxes);
}

}  // namespace grabcut3d
