#include "grabcut3d/evaluation/cut_discrepancy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <tuple>

#include <Eigen/Geometry>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {
namespace {

struct MeshEdge {
  std::int32_t a = 0, b = 0;  // a < b
  std::vector<std::int32_t> faces;
};

std::vector<MeshEdge> meshEdges(const MeshArrays& mesh) {
  std::vector<std::tuple<std::int32_t, std::int32_t, std::int32_t>> half;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    const std::int64_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
    for (std::int64_t k = begin; k < end; ++k) {
      const std::int32_t u = mesh.face_vertices[k];
      const std::int32_t v = mesh.face_vertices[k + 1 < end ? k + 1 : begin];
      if (u != v) half.emplace_back(std::min(u, v), std::max(u, v), f);
    }
  }
  std::sort(half.begin(), half.end());
  std::vector<MeshEdge> edges;
  for (std::size_t i = 0; i < half.size(); ++i) {
    const auto [a, b, f] = half[i];
    if (edges.empty() || edges.back().a != a || edges.back().b != b) edges.push_back({a, b, {}});
    edges.back().faces.push_back(f);
  }
  return edges;
}

std::vector<std::uint8_t> cutEdges(const std::vector<MeshEdge>& edges,
                                   const std::vector<std::int32_t>& labels) {
  std::vector<std::uint8_t> cut(edges.size(), 0);
  for (std::size_t e = 0; e < edges.size(); ++e)
    for (std::int32_t f : edges[e].faces) cut[e] |= labels[f] != labels[edges[e].faces[0]];
  return cut;
}

double length(const MeshArrays& mesh, std::int32_t a, std::int32_t b) {
  return static_cast<double>((mesh.points[a] - mesh.points[b]).norm());
}

// Distance of every vertex to the vertices of the cut edges.
std::vector<double> distanceToCut(const MeshArrays& mesh, const std::vector<MeshEdge>& edges,
                                  const std::vector<std::uint8_t>& cut) {
  const std::int32_t n = mesh.numPoints();
  std::vector<std::int64_t> offsets(n + 1, 0);
  for (const auto& e : edges) ++offsets[e.a + 1], ++offsets[e.b + 1];
  for (std::int32_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  std::vector<std::int32_t> neighbours(offsets.back());
  std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& e : edges) neighbours[fill[e.a]++] = e.b, neighbours[fill[e.b]++] = e.a;

  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(n, infinity);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<std::int32_t> sources;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!cut[e]) continue;
    for (std::int32_t v : {edges[e].a, edges[e].b}) {
      if (distance[v] == 0) continue;
      distance[v] = 0, queue.emplace(0.0, v), sources.push_back(v);
    }
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    for (std::int64_t k = offsets[v]; k < offsets[v + 1]; ++k) {
      const std::int32_t w = neighbours[k];
      const double through = d + length(mesh, v, w);
      if (through < distance[w]) distance[w] = through, queue.emplace(through, w);
    }
  }
  for (std::int32_t v = 0; v < n; ++v) {
    if (distance[v] != infinity) continue;
    for (std::int32_t s : sources) distance[v] = std::min(distance[v], length(mesh, v, s));
  }
  return distance;
}

double directedDiscrepancy(const MeshArrays& mesh, const std::vector<MeshEdge>& edges,
                           const std::vector<std::uint8_t>& from,
                           const std::vector<double>& distance) {
  double sum = 0, total = 0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!from[e]) continue;
    const double l = length(mesh, edges[e].a, edges[e].b);
    sum += l * 0.5 * (distance[edges[e].a] + distance[edges[e].b]);
    total += l;
  }
  return total > 0 ? sum / total : 0.0;
}

double averageRadius(const MeshArrays& mesh) {
  std::vector<Eigen::Vector3d> centroids(mesh.numFaces());
  std::vector<double> areas(mesh.numFaces());
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f) {
    const std::int64_t begin = mesh.face_offsets[f], end = mesh.face_offsets[f + 1];
    const Eigen::Vector3d origin = mesh.points[mesh.face_vertices[begin]].cast<double>();
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
    double area = 0;
    for (std::int64_t k = begin; k < end; ++k)
      mean += mesh.points[mesh.face_vertices[k]].cast<double>();
    for (std::int64_t k = begin + 1; k + 1 < end; ++k) {
      const Eigen::Vector3d p = mesh.points[mesh.face_vertices[k]].cast<double>();
      const Eigen::Vector3d q = mesh.points[mesh.face_vertices[k + 1]].cast<double>();
      const double a = 0.5 * (p - origin).cross(q - origin).norm();
      weighted += a * (origin + p + q) / 3.0, area += a;
    }
    centroids[f] =
        area > 0 ? Eigen::Vector3d(weighted / area) : Eigen::Vector3d(mean / double(end - begin));
    areas[f] = area;
    centre += area * centroids[f], total += area;
  }
  if (total <= 0) return 0.0;
  centre /= total;
  double radius = 0;
  for (std::int32_t f = 0; f < mesh.numFaces(); ++f)
    radius += areas[f] * (centroids[f] - centre).norm();
  return radius / total;
}

}  // namespace

double cutDiscrepancy(const MeshArrays& mesh, const std::vector<std::int32_t>& first,
                      const std::vector<std::int32_t>& second) {
  const auto faces = static_cast<std::size_t>(mesh.numFaces());
  if (first.size() != faces || second.size() != faces) {
    throw Error("cut discrepancy: labellings of " + std::to_string(first.size()) + " and " +
                std::to_string(second.size()) + " faces for a mesh of " + std::to_string(faces) +
                " faces");
  }
  const std::vector<MeshEdge> edges = meshEdges(mesh);
  const std::vector<std::uint8_t> cut1 = cutEdges(edges, first), cut2 = cutEdges(edges, second);
  const bool has1 = std::find(cut1.begin(), cut1.end(), 1) != cut1.end();
  const bool has2 = std::find(cut2.begin(), cut2.end(), 1) != cut2.end();
  if (!has1 && !has2) return 0.0;
  if (has1 != has2) return std::numeric_limits<double>::quiet_NaN();
  const double radius = averageRadius(mesh);
  if (radius <= 0) throw Error("cut discrepancy: the mesh has no area");
  const double d12 = directedDiscrepancy(mesh, edges, cut1, distanceToCut(mesh, edges, cut2));
  const double d21 = directedDiscrepancy(mesh, edges, cut2, distanceToCut(mesh, edges, cut1));
  return (d12 + d21) / radius;
}

}  // namespace grabcut3d
