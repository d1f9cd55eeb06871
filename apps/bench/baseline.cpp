#include "baseline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "boost_flow.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/stage_timer.h"

namespace grabcut3d::bench {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Eigen::Vector3d point(vtkPoints* points, vtkIdType id) {
  double p[3];
  points->GetPoint(id, p);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

// The centroid (area-weighted over a fan), Newell normal and area of a polygon: the expressions
// of grabcut3d's face geometry, evaluated in the same order, so both pipelines see the same
// numbers.
void faceGeometry(vtkPoints* points, const vtkIdType* ids, vtkIdType size,
                  Eigen::Vector3d& centroid, Eigen::Vector3d& normal, double& area) {
  const Eigen::Vector3d origin = point(points, ids[0]);
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double fan_area = 0.0;
  for (vtkIdType k = 0; k < size; ++k) {
    const Eigen::Vector3d a = point(points, ids[k]) - origin;
    const vtkIdType next = (k + 1 == size) ? 0 : k + 1;
    const Eigen::Vector3d b = point(points, ids[next]) - origin;
    newell += a.cross(b);
    mean += a;
    if (k > 0 && next != 0) {
      const double triangle = 0.5 * a.cross(b).norm();
      weighted += triangle * (a + b) / 3.0;
      fan_area += triangle;
    }
  }
  const double length = newell.norm();
  area = 0.5 * length;
  normal = length > 0.0 ? Eigen::Vector3d(newell / length) : Eigen::Vector3d::Zero();
  centroid = origin + (fan_area > 0.0 ? Eigen::Vector3d(weighted / fan_area)
                                      : Eigen::Vector3d(mean / double(size)));
}

struct Link {
  std::int32_t neighbour;
  double geodesic;
};

using DijkstraGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

}  // namespace

BaselineResult runBaseline(vtkPolyData* mesh, const std::vector<BoxPrompt>& boxes,
                           const Parameters& parameters) {
  if (!std::isinf(parameters.energy.hard_background_cost)) {
    throw std::invalid_argument("baseline: needs hard background (infinite K)");
  }
  BaselineResult result;
  StageTimer timer(result.timings);
  // --- ingestion: cells, centroids, normals, areas of the whole mesh.
  auto ingestion = timer.stage("ingestion");
  mesh->BuildCells();
  const vtkIdType n = mesh->GetNumberOfCells();
  if (n != mesh->GetNumberOfPolys()) throw std::invalid_argument("baseline: polygons only");
  vtkPoints* points = mesh->GetPoints();
  std::vector<Eigen::Vector3d> centroid(n), normal(n);
  std::vector<double> area(n);
  for (vtkIdType c = 0; c < n; ++c) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, size, ids);
    faceGeometry(points, ids, size, centroid[c], normal[c], area[c]);
  }
  ingestion.stop();

  // --- frustum: the initial foreground F.
  auto frustum = timer.stage("frustum");
  std::vector<std::uint8_t> foreground(n, 0);
  for (vtkIdType c = 0; c < n; ++c) {
    bool inside = true;
    for (const BoxPrompt& box : boxes) inside = inside && box.contains(centroid[c]);
    foreground[c] = inside ? 1 : 0;
    result.initial_foreground += inside ? 1 : 0;
  }
  frustum.stop();

  // --- adjacency: VTK's links, the edge neighbours of every face, d_delta per link.
  auto adjacency = timer.stage("adjacency");
  mesh->BuildLinks();
  std::vector<std::int64_t> offsets(n + 1, 0);
  std::vector<Link> links;
  links.reserve(static_cast<std::size_t>(3 * n));
  vtkNew<vtkIdList> neighbours;
  for (vtkIdType c = 0; c < n; ++c) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, size, ids);
    const std::size_t first = links.size();
    for (vtkIdType k = 0; k < size; ++k) {
      const vtkIdType a = ids[k], b = ids[(k + 1) % size];
      if (a == b) continue;
      mesh->GetCellEdgeNeighbors(c, a, b, neighbours);
      if (neighbours->GetNumberOfIds() == 0) continue;
      // The midpoint as grabcut3d forms it: the float coordinates summed, then halved.
      const Eigen::Vector3d midpoint =
          0.5 * (point(points, a).cast<float>() + point(points, b).cast<float>()).cast<double>();
      for (vtkIdType m = 0; m < neighbours->GetNumberOfIds(); ++m) {
        const vtkIdType j = neighbours->GetId(m);
        const double length = (centroid[c] - midpoint).norm() + (midpoint - centroid[j]).norm();
        links.push_back({static_cast<std::int32_t>(j), length});
      }
    }
    // One link per neighbour, sorted, the shortest kept (two shared edges).
    std::sort(links.begin() + first, links.end(), [](const Link& x, const Link& y) {
      return x.neighbour != y.neighbour ? x.neighbour < y.neighbour : x.geodesic < y.geodesic;
    });
    const auto last =
        std::unique(links.begin() + first, links.end(),
                    [](const Link& x, const Link& y) { return x.neighbour == y.neighbour; });
    links.erase(last, links.end());
    offsets[c + 1] = static_cast<std::int64_t>(links.size());
  }
  adjacency.stop();

  // --- weights: D and the smoothness of every link of the mesh.
  auto weights = timer.stage("weights");
  const std::size_t m = links.size();
  std::vector<double> distance(m), smoothness(m), angular(m);
  double geodesic_sum = 0.0, angular_sum = 0.0;
  std::int64_t normalising = 0;
  for (vtkIdType i = 0; i < n; ++i) {
    for (std::int64_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      const std::int32_t j = links[k].neighbour;
      angular[k] = angularDistance(normal[i], centroid[i], normal[j], centroid[j], parameters);
      if (i < j && (foreground[i] || foreground[j])) {
        geodesic_sum += links[k].geodesic;
        angular_sum += angular[k];
        ++normalising;
      }
    }
  }
  const double mean_geodesic = normalising > 0 ? geodesic_sum / double(normalising) : 0.0;
  const double mean_angular = normalising > 0 ? angular_sum / double(normalising) : 0.0;
  const double geodesic_scale = mean_geodesic > 0.0 ? parameters.energy.alpha / mean_geodesic : 0.0;
  const double angular_scale =
      mean_angular > 0.0 ? (1.0 - parameters.energy.alpha) / mean_angular : 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    distance[k] = geodesic_scale * links[k].geodesic + angular_scale * angular[k];
    smoothness[k] = std::exp(-distance[k] / parameters.energy.sigma_v);
  }
  angular = {};
  weights.stop();

  // --- the refinement loop (each stage summed over the iterations).
  std::vector<std::int32_t> node_of(n, -1);
  std::vector<std::int32_t> face_of;
  std::vector<double> path(n), background_cost(n, 0.0);
  while (result.iterations < parameters.max_iterations) {
    // data term: Dijkstra from a super-source through F.
    auto data_term = timer.stage("data_term");
    face_of.clear();
    for (vtkIdType f = 0; f < n; ++f) {
      node_of[f] = foreground[f] ? static_cast<std::int32_t>(face_of.size()) : -1;
      if (foreground[f]) face_of.push_back(static_cast<std::int32_t>(f));
    }
    const std::size_t nf = face_of.size();
    std::vector<double> g(nf + 1, kInfinity);
    {
      DijkstraGraph graph(nf + 1);
      const std::size_t source = nf;
      for (std::size_t v = 0; v < nf; ++v) {
        const std::int32_t f = face_of[v];
        double start = kInfinity;
        for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k) {
          const std::int32_t j = links[k].neighbour;
          if (!foreground[j]) {
            start = std::min(start, distance[k]);
          } else {
            boost::add_edge(v, static_cast<std::size_t>(node_of[j]), distance[k], graph);
          }
        }
        if (start < kInfinity) boost::add_edge(source, v, start, graph);
      }
      boost::dijkstra_shortest_paths(
          graph, source,
          boost::distance_map(
              boost::make_iterator_property_map(g.begin(), boost::get(boost::vertex_index, graph)))
              .distance_inf(kInfinity));
    }
    double sum = 0.0;
    std::int64_t count = 0;
    for (std::size_t v = 0; v < nf; ++v) {
      if (g[v] < kInfinity) sum += g[v], ++count;
    }
    const double mean = count > 0 ? sum / double(count) : 0.0;
    for (std::size_t v = 0; v < nf; ++v) {
      const double normalised = g[v] == kInfinity ? kInfinity : (mean > 0 ? g[v] / mean : 0);
      background_cost[face_of[v]] = 1.0 - std::exp(-normalised / parameters.energy.sigma_u);
    }
    data_term.stop();

    // graph build: a new Boost flow network over F.
    auto graph_build = timer.stage("graph_build");
    BoostFlowGraph network(nf);
    for (std::size_t v = 0; v < nf; ++v) {
      const std::int32_t f = face_of[v];
      double sink = 0.0;
      for (std::int64_t k = offsets[f]; k < offsets[f + 1]; ++k) {
        const std::int32_t j = links[k].neighbour;
        const double capacity = parameters.energy.gamma * smoothness[k];
        if (!foreground[j]) {
          sink += capacity;
        } else if (f < j) {
          network.addEdge(v, static_cast<std::size_t>(node_of[j]), capacity);
        }
      }
      network.setTerminals(v, background_cost[f], sink);
    }
    graph_build.stop();

    // max-flow: Boost's BK, the source side read from its colours.
    auto max_flow = timer.stage("max_flow");
    const double flow = network.solve();
    if (result.iterations == 0) result.first_flow = flow;
    std::vector<std::uint8_t> labels(n, 0);
    for (std::size_t v = 0; v < nf; ++v) labels[face_of[v]] = network.sourceSide(v) ? 1 : 0;
    max_flow.stop();

    // component filter: the object's connected part that the data term holds most strongly
    // (largest sum of U(0) = 1 - exp(-G / sigma_u)), as GrabCutSolver applies keepLargestComponent.
    auto component_filter = timer.stage("component_filter");
    if (parameters.component_filter.enabled) {
      std::vector<std::int32_t> component(n, -1), queue;
      std::int32_t best = -1, components = 0;
      double best_area = -1.0;
      for (std::int32_t face : face_of) {
        if (!labels[face] || component[face] >= 0) continue;
        const std::int32_t id = components++;
        double part_area = 0.0;
        component[face] = id;
        queue.assign(1, face);
        for (std::size_t head = 0; head < queue.size(); ++head) {
          const std::int32_t i = queue[head];
          part_area += background_cost[i];
          for (std::int64_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            const std::int32_t j = links[k].neighbour;
            if (labels[j] && component[j] < 0) component[j] = id, queue.push_back(j);
          }
        }
        if (part_area > best_area) best_area = part_area, best = id;
      }
      for (std::int32_t face : face_of) labels[face] = component[face] == best && best >= 0;
    }
    component_filter.stop();

    ++result.iterations;
    result.converged = labels == foreground;
    foreground = std::move(labels);
    if (result.converged) break;
  }
  auto output = timer.stage("output");
  for (vtkIdType f = 0; f < n; ++f) {
    if (foreground[f]) result.object.push_back(static_cast<std::int32_t>(f));
  }
  output.stop();  // before the result leaves
  return result;
}

}  // namespace grabcut3d::bench
