#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace grabcut3d {

/// The graph every stage after ingestion reads: one node per mesh face (or per point of a
/// cloud), undirected neighbour links stored both ways in CSR form.
///
/// Shapes, with n = numNodes() and m = number of directed links (twice the undirected ones):
///   positions    n   node position: a face's centroid (a point for clouds)
///   normals      n   unit normal (zero vector where it is undefined, e.g. a degenerate face)
///   areas        n   face area (for clouds: the surface a point stands for, see cloud_graph.h)
///   offsets      n+1 links of node i are [offsets[i], offsets[i+1])
///   neighbors    m   the node at the other end of each link
///   geodesic     m   d_delta of the link: centroid -> shared-edge midpoint -> centroid for faces,
///                    the point distance for clouds
///   colours      n/0 optional per-node RGB in [0, 1]: a face's is the mean of its vertices'
///                    colours, a point's its own; empty when the input has no colour (then the
///                    colour term, Parameters::Colour::weight, is inactive)
/// Links of a node are sorted by neighbour index and appear once per neighbour, so the graph
/// is simple and symmetric: j in N(i) iff i in N(j), with equal geodesic both ways.
struct SurfaceGraph {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> areas;
  std::vector<std::int64_t> offsets{0};
  std::vector<std::int32_t> neighbors;
  std::vector<double> geodesic;
  std::vector<Eigen::Vector3f> colours;

  std::int32_t numNodes() const { return static_cast<std::int32_t>(positions.size()); }
  std::int64_t numLinks() const { return static_cast<std::int64_t>(neighbors.size()); }
  std::int64_t degree(std::int32_t node) const { return offsets[node + 1] - offsets[node]; }
};

/// Throws grabcut3d::Error describing the first broken invariant (array sizes, sorted and
/// unique neighbours, symmetry, matching geodesic both ways, no self links).
void checkSurfaceGraph(const SurfaceGraph& graph);

/// A (possibly partial) directed link list turned into a SurfaceGraph's CSR arrays: links are
/// sorted by (source, target) with a counting sort, duplicates merged keeping the smallest
/// geodesic. The caller supplies both directions of every undirected link.
struct LinkList {
  std::vector<std::int32_t> source;
  std::vector<std::int32_t> target;
  std::vector<double> geodesic;
};
void assignLinks(const LinkList& links, SurfaceGraph& graph);

}  // namespace grabcut3d
