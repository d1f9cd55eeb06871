#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// Connected parts of the nodes with `member` set (one flag per node), over the links k from
/// node i for which `joins(i, k)` holds (k indexes SurfaceGraph::neighbors; a link must join in
/// both directions for the parts to be symmetric, as D and the labels are). `part` gets one entry
/// per node: the part's id, in order of the parts' smallest nodes, -1 outside `member`. Returns the
/// number of parts.
template <typename Joins>
std::int32_t labelComponents(const SurfaceGraph& graph, const std::vector<std::uint8_t>& member,
                             std::vector<std::int32_t>& part, Joins joins) {
  const std::int32_t n = graph.numNodes();
  part.assign(n, -1);
  std::vector<std::int32_t> queue;
  std::int32_t count = 0;
  for (std::int32_t seed = 0; seed < n; ++seed) {
    if (!member[seed] || part[seed] >= 0) continue;
    const std::int32_t id = count++;
    part[seed] = id;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::int32_t i = queue[head];
      for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k) {
        const std::int32_t j = graph.neighbors[k];
        if (member[j] && part[j] < 0 && joins(i, k)) {
          part[j] = id;
          queue.push_back(j);
        }
      }
    }
  }
  return count;
}

/// The same over every link.
inline std::int32_t labelComponents(const SurfaceGraph& graph,
                                    const std::vector<std::uint8_t>& member,
                                    std::vector<std::int32_t>& part) {
  return labelComponents(graph, member, part, [](std::int32_t, std::int64_t) { return true; });
}

}  // namespace grabcut3d
