#include "grabcut3d/algorithm/mesh_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "grabcut3d/algorithm/detail/mesh_errors.h"
#include "grabcut3d/algorithm/detail/polygon_geometry.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/graph_components.h"
#include "grabcut3d/algorithm/large_page_allocator.h"

namespace grabcut3d {

void MeshArrays::addFace(std::initializer_list<std::int32_t> vertices) {
  face_vertices.insert(face_vertices.end(), vertices.begin(), vertices.end());
  face_offsets.push_back(static_cast<std::int64_t>(face_vertices.size()));
}

namespace {

// `faces`: the subset to check, in increasing order; nullptr checks every face (and then every
// vertex, used or not, once).
void validateMesh(const MeshArrays& mesh, const std::vector<std::int32_t>* faces) {
  if (mesh.face_offsets.empty() || mesh.face_offsets.front() != 0 ||
      mesh.face_offsets.back() != static_cast<std::int64_t>(mesh.face_vertices.size())) {
    throw Error("mesh: face offsets do not span the face vertex list");
  }
  const std::size_t count = faces ? faces->size() : static_cast<std::size_t>(mesh.numFaces());
  for (std::size_t node = 0; node < count; ++node) {
    const std::int32_t f = faces ? (*faces)[node] : static_cast<std::int32_t>(node);
    if (f < 0 || f >= mesh.numFaces() || (node > 0 && faces && (*faces)[node - 1] >= f)) {
      throw Error("mesh: the face subset must list faces in increasing order, without repeats");
    }
    const std::int64_t size = mesh.face_offsets[f + 1] - mesh.face_offsets[f];
    if (size < 3) detail::throwTooFewCorners(f, size);
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
      const std::int32_t v = mesh.face_vertices[k];
      if (v < 0 || v >= mesh.numPoints()) detail::throwVertexOutOfRange(f, v, mesh.numPoints());
      if (faces && !mesh.points[v].allFinite()) detail::throwNotFinite(v);
    }
  }
  if (!faces) {
    for (std::int32_t v = 0; v < mesh.numPoints(); ++v) {
      if (!mesh.points[v].allFinite()) detail::throwNotFinite(v);
    }
  }
}

// Centroid, normal and area of face f (polygon_geometry.h).
void faceGeometry(const MeshArrays& mesh, std::int32_t f, Eigen::Vector3d& centroid,
                  Eigen::Vector3d& normal, double& area) {
  const std::int32_t* corners = mesh.face_vertices.data() + mesh.face_offsets[f];
  detail::polygonGeometry(
      mesh.face_offsets[f + 1] - mesh.face_offsets[f],
      [&](std::int64_t k) -> Eigen::Vector3d { return mesh.points[corners[k]].cast<double>(); },
      centroid, normal, area);
}

// Sorts each node's links by neighbour and merges the links of faces sharing several edges
// into one, keeping the smallest geodesic: what assignLinks makes of a link list.
void sortAndMergeLinks(SurfaceGraph& graph) {
  std::vector<std::int64_t>& offsets = graph.offsets;
  std::int64_t written = 0, begin = 0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    const std::int64_t end = offsets[i + 1];
    // A face has a handful of links: an insertion sort.
    for (std::int64_t k = begin + 1; k < end; ++k) {
      const std::int32_t neighbor = graph.neighbors[k];
      const double geodesic = graph.geodesic[k];
      std::int64_t j = k;
      for (; j > begin && graph.neighbors[j - 1] > neighbor; --j) {
        graph.neighbors[j] = graph.neighbors[j - 1];
        graph.geodesic[j] = graph.geodesic[j - 1];
      }
      graph.neighbors[j] = neighbor;
      graph.geodesic[j] = geodesic;
    }
    offsets[i] = written;
    for (std::int64_t k = begin; k < end; ++k) {
      if (written > offsets[i] && graph.neighbors[written - 1] == graph.neighbors[k]) {
        graph.geodesic[written - 1] = std::min(graph.geodesic[written - 1], graph.geodesic[k]);
      } else {
        graph.neighbors[written] = graph.neighbors[k];
        graph.geodesic[written] = graph.geodesic[k];
        ++written;
      }
    }
    begin = end;
  }
  offsets[graph.numNodes()] = written;
  graph.neighbors.resize(static_cast<std::size_t>(written));
  graph.geodesic.resize(static_cast<std::size_t>(written));
}

// One polygon side, bucketed under its smaller vertex index.
struct HalfEdge {
  std::int32_t other_vertex;  // the larger index
  std::int32_t face;
  bool forward;  // the face walks small -> large
};

}  // namespace

Eigen::Vector3d faceCentroid(const MeshArrays& mesh, std::int32_t face) {
  const std::int32_t* corners = mesh.face_vertices.data() + mesh.face_offsets[face];
  return detail::polygonCentroid(
      mesh.face_offsets[face + 1] - mesh.face_offsets[face],
      [&](std::int64_t k) -> Eigen::Vector3d { return mesh.points[corners[k]].cast<double>(); });
}

std::vector<Eigen::Vector3d> faceCentroids(const MeshArrays& mesh) {
  validateMesh(mesh, nullptr);
  std::vector<Eigen::Vector3d> centroids(mesh.numFaces());
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) centroids[f] = faceCentroid(mesh, f);
  return centroids;
}

std::vector<std::int32_t> faceRegion(const MeshArrays& mesh,
                                     const std::vector<std::uint8_t>& core) {
  if (core.size() != static_cast<std::size_t>(mesh.numFaces())) {
    throw Error("face region: " + std::to_string(core.size()) + " mask entries for " +
                std::to_string(mesh.numFaces()) + " faces");
  }
  // A face sharing an edge with a core face shares two of its vertices; faces with two marked
  // vertices are a superset of the edge ring, which is harmless (they are background).
  std::vector<std::uint8_t> marked(mesh.points.size(), 0);
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    if (!core[f]) continue;
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
      const std::int32_t v = mesh.face_vertices[k];
      if (v >= 0 && v < mesh.numPoints()) marked[v] = 1;
    }
  }
  std::vector<std::int32_t> region;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    int hits = 0;
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1] && hits < 2; ++k) {
      const std::int32_t v = mesh.face_vertices[k];
      hits += v >= 0 && v < mesh.numPoints() && marked[v];
    }
    if (core[f] || hits >= 2) region.push_back(f);
  }
  return region;
}

SurfaceGraph buildFaceGraph(const MeshArrays& mesh, MeshTopologyReport* report,
                            const CancelToken& cancel) {
  std::vector<std::int32_t> all(mesh.numFaces());
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) all[f] = f;
  return buildFaceGraph(mesh, all, report, cancel);
}

SurfaceGraph buildFaceGraph(const MeshArrays& mesh, const std::vector<std::int32_t>& faces,
                            MeshTopologyReport* report, const CancelToken& cancel) {
  validateMesh(mesh, &faces);
  cancel.throwIfCancelled();
  MeshTopologyReport stats;
  const std::int32_t num_faces = static_cast<std::int32_t>(faces.size());
  SurfaceGraph graph;
  graph.positions.resize(num_faces);
  graph.normals.resize(num_faces);
  graph.areas.resize(num_faces);
  for (std::int32_t node = 0; node < num_faces; ++node) {
    faceGeometry(mesh, faces[node], graph.positions[node], graph.normals[node], graph.areas[node]);
    if (graph.areas[node] == 0.0) ++stats.degenerate_faces;
  }
  cancel.throwIfCancelled();

  // Counting sort of polygon sides by their smaller vertex (renumbered densely over the faces'
  // vertices): sides sharing both vertices then sit together in a short bucket, which beats a
  // global sort and a hash map.
  detail::LargeArray<std::int32_t> local_vertex(mesh.points.size(), -1);
  std::int32_t num_points = 0;
  for (std::int32_t f : faces) {
    for (std::int64_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
      std::int32_t& local = local_vertex[mesh.face_vertices[k]];
      if (local < 0) local = num_points++;
    }
  }
  detail::LargeArray<std::int64_t> bucket(static_cast<std::size_t>(num_points) + 1, 0);
  auto for_each_side = [&](auto&& visit) {
    for (std::int32_t node = 0; node < num_faces; ++node) {
      const std::int32_t f = faces[node];
      const std::int64_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
      for (std::int64_t k = begin; k < end; ++k) {
        const std::int32_t a = local_vertex[mesh.face_vertices[k]];
        const std::int32_t b = local_vertex[mesh.face_vertices[k + 1 == end ? begin : k + 1]];
        if (a != b) visit(a, b, node);
      }
    }
  };
  for_each_side(
      [&](std::int32_t a, std::int32_t b, std::int32_t) { ++bucket[std::min(a, b) + 1]; });
  for (std::int32_t v = 0; v < num_points; ++v) bucket[v + 1] += bucket[v];
  detail::LargeArray<HalfEdge> sides(static_cast<std::size_t>(bucket.back()));
  {
    detail::LargeArray<std::int64_t> fill(bucket.begin(), bucket.end() - 1);
    for_each_side([&](std::int32_t a, std::int32_t b, std::int32_t node) {
      sides[fill[std::min(a, b)]++] = HalfEdge{std::max(a, b), node, a < b};
    });
  }
  // Midpoints need the original vertices of the local numbering.
  detail::LargeArray<std::int32_t> global_vertex(num_points);
  for (std::size_t v = 0; v < local_vertex.size(); ++v) {
    if (local_vertex[v] >= 0) global_vertex[local_vertex[v]] = static_cast<std::int32_t>(v);
  }
  local_vertex = {};
  cancel.throwIfCancelled();

  // Buckets hold a vertex's few sides: an insertion sort, stable so faces stay in order. Then
  // visit(v, group, group_end) for each edge: the sides of v sharing their other vertex.
  using SideIterator = detail::LargeArray<HalfEdge>::iterator;
  auto for_each_edge = [&](auto&& visit) {
    for (std::int32_t v = 0; v < num_points; ++v) {
      const auto first = sides.begin() + bucket[v], last = sides.begin() + bucket[v + 1];
      for (auto group = first; group != last;) {
        auto group_end = group;
        while (group_end != last && group_end->other_vertex == group->other_vertex) ++group_end;
        visit(v, group, group_end);
        group = group_end;
      }
    }
  };
  for (std::int32_t v = 0; v < num_points; ++v) {
    const auto first = sides.begin() + bucket[v], last = sides.begin() + bucket[v + 1];
    for (auto i = first; i != last; ++i) {
      const HalfEdge side = *i;
      auto j = i;
      for (; j != first && (j - 1)->other_vertex > side.other_vertex; --j) *j = *(j - 1);
      *j = side;
    }
  }
  cancel.throwIfCancelled();
  // The links go straight into the CSR arrays: one pass counts each face's links, a second
  // writes them. Cheaper than a link list sorted afterwards, mostly in memory first touched.
  std::vector<std::int64_t>& offsets = graph.offsets;
  offsets.assign(static_cast<std::size_t>(num_faces) + 1, 0);
  // Manifold edges, with whether their two faces walk them the same way (a winding
  // disagreement), as a CSR of their own for the orientation walk below, filled alike.
  detail::LargeArray<std::int64_t> m_offsets(static_cast<std::size_t>(num_faces) + 1, 0);
  for_each_edge([&](std::int32_t, SideIterator group, SideIterator group_end) {
    const std::ptrdiff_t size = group_end - group;
    if (size == 1) ++stats.boundary_edges;
    if (size == 2) ++stats.manifold_edges;
    if (size > 2) ++stats.nonmanifold_edges;
    for (auto x = group; x != group_end; ++x) {
      for (auto y = x + 1; y != group_end; ++y) {
        if (x->face == y->face) continue;
        ++offsets[x->face + 1];
        ++offsets[y->face + 1];
        if (size == 2) {
          ++m_offsets[x->face + 1];
          ++m_offsets[y->face + 1];
        }
      }
    }
  });
  for (std::int32_t f = 0; f < num_faces; ++f) {
    offsets[f + 1] += offsets[f];
    m_offsets[f + 1] += m_offsets[f];
  }
  graph.neighbors.resize(static_cast<std::size_t>(offsets.back()));
  graph.geodesic.resize(static_cast<std::size_t>(offsets.back()));
  detail::LargeArray<std::pair<std::int32_t, std::uint8_t>> m_links(
      static_cast<std::size_t>(m_offsets.back()));
  {
    detail::LargeArray<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
    detail::LargeArray<std::int64_t> m_fill(m_offsets.begin(), m_offsets.end() - 1);
    for_each_edge([&](std::int32_t v, SideIterator group, SideIterator group_end) {
      // In double before the sum: two floats near FLT_MAX add up to infinity (found by fuzzing).
      const Eigen::Vector3d midpoint =
          0.5 * (mesh.points[global_vertex[v]].cast<double>() +
                 mesh.points[global_vertex[group->other_vertex]].cast<double>());
      for (auto x = group; x != group_end; ++x) {
        for (auto y = x + 1; y != group_end; ++y) {
          if (x->face == y->face) continue;
          const double length = (graph.positions[x->face] - midpoint).norm() +
                                (midpoint - graph.positions[y->face]).norm();
          graph.neighbors[fill[x->face]] = y->face;
          graph.geodesic[fill[x->face]++] = length;
          graph.neighbors[fill[y->face]] = x->face;
          graph.geodesic[fill[y->face]++] = length;
          if (group_end - group == 2) {
            const std::uint8_t same_direction = x->forward == y->forward;
            m_links[m_fill[x->face]++] = {y->face, same_direction};
            m_links[m_fill[y->face]++] = {x->face, same_direction};
          }
        }
      }
    });
  }
  cancel.throwIfCancelled();
  sortAndMergeLinks(graph);
  cancel.throwIfCancelled();

  // Orientation: propagate a flip bit across manifold edges (flip differs where the windings
  // agree), one breadth-first walk per component over the CSR of the manifold edges.
  std::vector<std::int8_t> flip(num_faces, -1);
  std::vector<std::int32_t> component_faces;
  for (std::int32_t seed = 0; seed < num_faces; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    component_faces.clear();
    component_faces.push_back(seed);
    double kept_area = 0.0, flipped_area = 0.0;
    for (std::size_t head = 0; head < component_faces.size(); ++head) {
      const std::int32_t f = component_faces[head];
      (flip[f] ? flipped_area : kept_area) += graph.areas[f];
      for (std::int64_t k = m_offsets[f]; k < m_offsets[f + 1]; ++k) {
        const auto [g, same_direction] = m_links[k];
        const std::int8_t wanted = static_cast<std::int8_t>(flip[f] ^ same_direction);
        if (flip[g] < 0) {
          flip[g] = wanted;
          component_faces.push_back(g);
        }
      }
    }
    const std::int8_t reverse_all = flipped_area > kept_area ? 1 : 0;
    for (std::int32_t f : component_faces) {
      flip[f] ^= reverse_all;
      if (flip[f]) {
        graph.normals[f] = -graph.normals[f];
        ++stats.flipped_faces;
      }
    }
  }

  cancel.throwIfCancelled();
  // Each manifold edge is listed from both of its faces: count both, halve.
  std::int64_t conflict_ends = 0;
  for (std::int32_t f = 0; f < num_faces; ++f) {
    for (std::int64_t k = m_offsets[f]; k < m_offsets[f + 1]; ++k) {
      const auto [g, same_direction] = m_links[k];
      conflict_ends += (flip[f] ^ flip[g]) != same_direction;
    }
  }
  stats.orientation_conflicts = conflict_ends / 2;

  // Components of the whole face graph (non-manifold links included).
  std::vector<std::int32_t> component;
  stats.components = labelComponents(graph, std::vector<std::uint8_t>(num_faces, 1), component);
  if (report) *report = stats;
  return graph;
}

}  // namespace grabcut3d
