#include "max_flow_checks.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace grabcut3d::max_flow_checks {

namespace {

bool badCapacity(double c) {
  return std::isnan(c) || c < 0;
}

}  // namespace

void checkNode(const char* solver, int node, int num_nodes) {
  if (node < 0 || node >= num_nodes)
    throw std::invalid_argument(std::string(solver) + ": node out of range");
}

void checkEdge(const char* solver, int i, int j, double cap_ij, double cap_ji, int num_nodes,
               std::size_t num_edges) {
  checkNode(solver, i, num_nodes);
  checkNode(solver, j, num_nodes);
  if (i == j) throw std::invalid_argument(std::string(solver) + "::addEdge: self loop");
  if (badCapacity(cap_ij) || badCapacity(cap_ji))
    throw std::invalid_argument(std::string(solver) + "::addEdge: negative or NaN capacity");
  if (num_edges >= static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
    throw std::length_error(std::string(solver) + "::addEdge: too many edges");
}

void checkTerminals(const char* solver, int node, double from_source, double to_sink,
                    int num_nodes) {
  checkNode(solver, node, num_nodes);
  if (badCapacity(from_source) || badCapacity(to_sink)) {
    throw std::invalid_argument(std::string(solver) +
                                "::setTerminalCapacities: negative or NaN capacity");
  }
}

void checkWarmStart(const char* solver, const std::vector<int>& order,
                    const std::vector<int>& downhill, int num_nodes) {
  if (!order.empty() && downhill.size() != static_cast<std::size_t>(num_nodes)) {
    throw std::invalid_argument(std::string(solver) +
                                "::setWarmStart: downhill needs one entry per node");
  }
  for (int v : order) checkNode(solver, v, num_nodes);
  for (int d : downhill)
    if (d >= num_nodes || d < -1)
      throw std::invalid_argument(std::string(solver) + "::setWarmStart: bad target");
}

}  // namespace grabcut3d::max_flow_checks
