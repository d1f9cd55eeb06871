#include "grabcut3d/algorithm/data_term.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

DataTerm computeDataTerm(const SurfaceGraph& graph, const EdgeWeights& weights,
                         const NodeMask& foreground, const Parameters& parameters,
                         const CancelToken& cancel) {
  const std::int32_t n = graph.numNodes();
  if (foreground.size() != static_cast<std::size_t>(n) ||
      weights.distance.size() != graph.neighbors.size()) {
    throw Error("data term: the foreground mask or the edge weights do not match the graph");
  }
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  DataTerm term;
  term.path_distance.assign(n, 0.0);
  term.background_cost.assign(n, 0.0);
  term.toward_background.assign(n, -1);

  // Sized up front: growing them by doubling would touch twice the memory.
  std::int64_t num_foreground = 0;
  for (std::int32_t i = 0; i < n; ++i) num_foreground += foreground[i] ? 1 : 0;
  term.settle_order.reserve(static_cast<std::size_t>(num_foreground));
  using Entry = std::pair<double, std::int32_t>;
  std::vector<Entry> heap;
  heap.reserve(static_cast<std::size_t>(num_foreground));
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue(std::greater<Entry>(),
                                                                            std::move(heap));
  for (std::int32_t i = 0; i < n; ++i) {
    if (!foreground[i]) continue;
    double start = kInfinity;
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      if (!foreground[graph.neighbors[k]]) start = std::min(start, weights.distance[k]);
    }
    term.path_distance[i] = start;
    if (start < kInfinity) queue.emplace(start, i);
  }
  CancelPoll cancel_poll(cancel);
  while (!queue.empty()) {
    cancel_poll.poll();
    const auto [distance, i] = queue.top();
    queue.pop();
    if (distance > term.path_distance[i]) continue;  // a stale entry
    term.settle_order.push_back(i);
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      const double through_i = distance + weights.distance[k];
      if (foreground[j] && through_i < term.path_distance[j]) {
        term.path_distance[j] = through_i;
        term.toward_background[j] = i;
        queue.emplace(through_i, j);
      }
    }
  }

  double sum = 0.0;
  std::int64_t count = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    if (foreground[i] && term.path_distance[i] < kInfinity) {
      sum += term.path_distance[i];
      ++count;
    }
  }
  term.mean_path_distance = count > 0 ? sum / double(count) : 0.0;
  const double sigma_u =
      parameters.energy.sigma_u *
      (weights.normals_filtered ? parameters.energy.filtered_sigma_u_factor : 1.0);
  for (std::int32_t i = 0; i < n; ++i) {
    if (!foreground[i]) continue;
    const double g = term.path_distance[i];
    // With <g> = 0 every reachable face sits on B itself: no evidence for the foreground.
    const double normalised = g == kInfinity
                                  ? kInfinity
                                  : (term.mean_path_distance > 0 ? g / term.mean_path_distance : 0);
    term.background_cost[i] = 1.0 - std::exp(-normalised / sigma_u);
  }
  return term;
}

}  // namespace grabcut3d
