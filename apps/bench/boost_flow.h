// A flow network in Boost's graph library, solved by boost::boykov_kolmogorov_max_flow.
#pragma once

#include <cstddef>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

namespace grabcut3d::bench {

/// Nodes 0..n-1, the source n and the sink n+1; every arc has its reverse (capacity 0 for the
/// terminal arcs), as boykov_kolmogorov_max_flow requires.
class BoostFlowGraph {
 public:
  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  struct Arc {
    double capacity = 0.0;
    double residual = 0.0;
    Traits::edge_descriptor reverse;
  };
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, Arc>;

  explicit BoostFlowGraph(std::size_t nodes)
      : graph_(nodes + 2), source_(nodes), sink_(nodes + 1) {}

  /// The undirected link u - v with the same capacity both ways.
  void addEdge(std::size_t u, std::size_t v, double capacity) {
    addArcPair(u, v, capacity, capacity);
  }
  void setTerminals(std::size_t v, double from_source, double to_sink) {
    if (from_source > 0.0) addArcPair(source_, v, from_source, 0.0);
    if (to_sink > 0.0) addArcPair(v, sink_, to_sink, 0.0);
  }

  double solve() {
    const std::size_t count = boost::num_vertices(graph_);
    colour_.assign(count, boost::gray_color);
    std::vector<long> distance(count, 0);
    std::vector<Traits::edge_descriptor> predecessor(count);
    const auto index = boost::get(boost::vertex_index, graph_);
    return boost::boykov_kolmogorov_max_flow(
        graph_, boost::get(&Arc::capacity, graph_), boost::get(&Arc::residual, graph_),
        boost::get(&Arc::reverse, graph_),
        boost::make_iterator_property_map(predecessor.begin(), index),
        boost::make_iterator_property_map(colour_.begin(), index),
        boost::make_iterator_property_map(distance.begin(), index), index, source_, sink_);
  }
  /// After solve(): in the source tree (black), i.e. reachable from the source in the residual
  /// graph.
  bool sourceSide(std::size_t v) const { return colour_[v] == boost::black_color; }

 private:
  void addArcPair(std::size_t u, std::size_t v, double cap_uv, double cap_vu) {
    const auto uv = boost::add_edge(u, v, graph_).first;
    const auto vu = boost::add_edge(v, u, graph_).first;
    graph_[uv].capacity = cap_uv;
    graph_[vu].capacity = cap_vu;
    graph_[uv].reverse = vu;
    graph_[vu].reverse = uv;
  }

  Graph graph_;
  std::size_t source_, sink_;
  std::vector<boost::default_color_type> colour_;
};

}  // namespace grabcut3d::bench
