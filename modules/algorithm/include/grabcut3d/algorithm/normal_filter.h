#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/node_mask.h"
#include "grabcut3d/algorithm/surface_graph.h"

namespace grabcut3d {

/// Below this many filtered nodes, one thread: two are 0.9x as fast at 4k nodes, 1.05-1.1x at
/// 6k, 1.3x at 10k and 1.7-1.9x from 50k (docs/benchmarks.md, "The second core").
constexpr std::size_t kParallelNormalFilterNodes = 6000;

/// The graph's node normals with the sensor noise filtered out and the creases kept:
/// `iterations` passes of bilateral normal filtering (Zheng et al., "Bilateral normal filtering
/// for mesh denoising", TVCG 2011) over the links, each pass
///   n_i <- normalise( sum over j in {i} and i's neighbours of a_j w(n_i, n_j) n_j ),
///   w(n_i, n_j) = exp(-|n_i - n_j|^2 / (2 sigma^2)),
/// a_j the node areas. Across a crease the normals differ by far more than `sigma`, so they are
/// not averaged together; the noise of a depth camera's mesh (normals a few tens of degrees
/// apart on a flat table) is. The kernel never quite vanishes, so many passes round a crease
/// off over a few links on either side (64 passes: a 60 degree fold turns over about 4 links
/// each way) while keeping its place. Zero normals (degenerate faces) stay zero and do not
/// count.
/// Only the nodes of `box_foreground` (F, one flag per node; empty: all) and their neighbours
/// are filtered, the others keep their normals: d_theta of the links that touch F needs no more.
/// Returns one unit (or zero) normal per node; 0 iterations return graph.normals.
/// With at least kParallelNormalFilterNodes nodes taking part, two cores and `threads` >= 2, the
/// nodes are split between two threads that meet after each half-pass: the same normals, bit
/// for bit (threads = 1: one thread, the bench's baseline).
std::vector<Eigen::Vector3d> filteredNormals(const SurfaceGraph& graph, int iterations,
                                             double sigma, const NodeMask& box_foreground = {},
                                             int threads = 2);

}  // namespace grabcut3d
