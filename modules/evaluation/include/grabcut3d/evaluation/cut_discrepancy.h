#pragma once

#include <cstdint>
#include <vector>

#include "grabcut3d/algorithm/mesh_graph.h"

namespace grabcut3d {

/// Cut discrepancy of Chen et al. (2009) between two face labellings of `mesh`.
///
/// The cut C(S) of a labelling is the set of mesh edges whose faces carry two or more different
/// labels (edges of a single face, on the mesh boundary, are never cut). The distance of a
/// vertex v to a cut, d_C(v), is the geodesic distance along mesh edges (Dijkstra over the
/// vertex graph, Euclidean edge lengths, all vertices of C as sources); a vertex that no path
/// joins to the cut (another connected component) uses the Euclidean distance to the nearest
/// vertex of the cut instead. The directed discrepancy is the length-weighted mean over the
/// edges (a, b) of C(S1) of (d_C(S2)(a) + d_C(S2)(b)) / 2, and
///   CD = (DCD(S1 => S2) + DCD(S2 => S1)) / avgRadius,
/// avgRadius the area-weighted mean distance of the face centroids to the area-weighted
/// centroid of the surface. Symmetric; 0 for identical partitions. When neither labelling has
/// a cut it is 0; when exactly one has, it is undefined and NaN is returned (grabcut3d_eval
/// counts such cases apart).
double cutDiscrepancy(const MeshArrays& mesh, const std::vector<std::int32_t>& first,
                      const std::vector<std::int32_t>& second);

}  // namespace grabcut3d
