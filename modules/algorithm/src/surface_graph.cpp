#include "grabcut3d/algorithm/surface_graph.h"

#include <algorithm>
#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

void assignLinks(const LinkList& links, SurfaceGraph& graph) {
  const std::int32_t n = graph.numNodes();
  const std::size_t m = links.source.size();
  if (links.target.size() != m || links.geodesic.size() != m) {
    throw Error("link list: source, target and geodesic arrays differ in length");
  }
  // Counting sort by target, then a stable counting sort by source: links of each node end up
  // sorted by neighbour without a comparison sort.
  std::vector<std::int64_t> count(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::size_t> by_target(m), by_source(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (links.source[k] < 0 || links.source[k] >= n || links.target[k] < 0 ||
        links.target[k] >= n) {
      throw Error("link list: link " + std::to_string(k) + " names a node outside [0, " +
                  std::to_string(n) + ")");
    }
    ++count[links.target[k] + 1];
  }
  for (std::int32_t i = 0; i < n; ++i) count[i + 1] += count[i];
  for (std::size_t k = 0; k < m; ++k) by_target[count[links.target[k]]++] = k;
  std::fill(count.begin(), count.end(), 0);
  for (std::size_t k = 0; k < m; ++k) ++count[links.source[k] + 1];
  for (std::int32_t i = 0; i < n; ++i) count[i + 1] += count[i];
  for (std::size_t k : by_target) by_source[count[links.source[k]]++] = k;

  graph.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  graph.neighbors.clear();
  graph.geodesic.clear();
  graph.neighbors.reserve(m);
  graph.geodesic.reserve(m);
  std::int32_t current = 0;
  for (std::size_t k : by_source) {
    const std::int32_t s = links.source[k], t = links.target[k];
    if (s == t) continue;
    while (current < s) graph.offsets[++current] = graph.numLinks();
    const bool duplicate = graph.numLinks() > graph.offsets[s] && graph.neighbors.back() == t;
    if (duplicate) {
      graph.geodesic.back() = std::min(graph.geodesic.back(), links.geodesic[k]);
    } else {
      graph.neighbors.push_back(t);
      graph.geodesic.push_back(links.geodesic[k]);
    }
  }
  while (current < n) graph.offsets[++current] = graph.numLinks();
}

void checkSurfaceGraph(const SurfaceGraph& graph) {
  const std::int32_t n = graph.numNodes();
  auto fail = [](const std::string& what) { throw Error("surface graph: " + what); };
  if (graph.normals.size() != graph.positions.size() ||
      graph.areas.size() != graph.positions.size())
    fail("positions, normals and areas differ in length");
  if (!graph.colours.empty() && graph.colours.size() != graph.positions.size())
    fail("colours are neither empty nor one per node");
  for (std::size_t i = 0; i < graph.colours.size(); ++i)
    if (!graph.colours[i].allFinite())
      fail("node " + std::to_string(i) + " has a non-finite colour");
  if (graph.offsets.size() != static_cast<std::size_t>(n) + 1 || graph.offsets.front() != 0 ||
      graph.offsets.back() != graph.numLinks())
    fail("offsets do not span the link arrays");
  if (graph.geodesic.size() != graph.neighbors.size()) fail("geodesic and neighbors differ");
  for (std::int32_t i = 0; i < n; ++i) {
    if (graph.offsets[i] > graph.offsets[i + 1])
      fail("offsets decrease at node " + std::to_string(i));
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
      const std::int32_t j = graph.neighbors[k];
      const std::string link = "link " + std::to_string(i) + "-" + std::to_string(j);
      if (j < 0 || j >= n) fail(link + " leaves the graph");
      if (j == i) fail(link + " is a self link");
      if (k > graph.offsets[i] && graph.neighbors[k - 1] >= j)
        fail("neighbours of node " + std::to_string(i) + " are not sorted and unique");
      const auto begin = graph.neighbors.begin() + graph.offsets[j];
      const auto end = graph.neighbors.begin() + graph.offsets[j + 1];
      const auto back = std::lower_bound(begin, end, i);
      if (back == end || *back != i) fail(link + " has no reverse link");
      if (graph.geodesic[back - graph.neighbors.begin()] != graph.geodesic[k])
        fail(link + " has a different geodesic each way");
    }
  }
}

}  // namespace grabcut3d
