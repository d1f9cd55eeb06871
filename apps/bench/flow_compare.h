// Max-flow alone: ours (BK, IBFS) against Boost's and PCL's Boykov-Kolmogorov on the same
// networks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/flow_network.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/parameters.h"

namespace grabcut3d::bench {

/// The flow network of the first refinement iteration, as GrabCutSolver builds it
/// (FlowNetwork::arrays): one node per face of the initial foreground F (box region graph), an
/// edge per link inside F, source capacity U(0) of the data term, sink capacity the sum of the
/// links into B, and the data term's warm start.
using FlowNetworkData = FlowNetworkArrays;

FlowNetworkData firstIterationNetwork(const MeshArrays& mesh,
                                      const std::vector<Eigen::Vector3d>& centroids,
                                      const std::vector<BoxPrompt>& boxes,
                                      const Parameters& parameters);

/// The network as a binary file (bench use only: native byte order, "GC3DFLOW" and version 1,
/// then the arrays with their lengths), so that solvers can be timed on a big scene's network
/// without generating the scene again. Throw std::runtime_error on I/O errors or a bad file.
void saveFlowNetwork(const FlowNetworkData& network, const std::string& path);
FlowNetworkData loadFlowNetwork(const std::string& path);

struct SolverRuns {
  std::string name;
  std::vector<double> build_seconds, solve_seconds;
  double flow = 0.0;
  std::int64_t source_side = 0;          ///< nodes on the source side
  std::int64_t differing_from_ours = 0;  ///< nodes whose side differs from ours (no warm start)
  double cut = 0.0;  ///< capacity of the cut its labels give (cutCapacity), summed alike for all
};

struct FlowComparison {
  int nodes = 0;
  std::int64_t edges = 0;
  std::vector<SolverRuns> solvers;  ///< ours, ours_warm, ibfs_warm, boost_bk, pcl_bk (or others)
  double max_relative_flow_difference = 0.0;  ///< between the solvers' own flow values
  double max_relative_cut_difference = 0.0;   ///< between their cuts' capacities
};

/// Builds and solves the network `repeat` times with each solver (fewer for `slow_repeat` for
/// Boost and PCL), timing the construction and the solve separately. Throws when the solvers'
/// cuts are not all minimum: their capacities must agree to 1e-9 relative (different minimum
/// cuts differ only by rounding), and each solver's own flow value must equal its cut to 1e-6
/// relative (a flow value is a sum of many augmentations, each rounded against residuals:
/// measured up to 5e-9 apart between solvers on these graphs).
FlowComparison compareMaxFlow(const FlowNetworkData& network, int repeat, int slow_repeat);
/// The same with a choice of solvers (those of allFlowSolvers(), "ibfs", IBFS without the warm
/// start, and "hpf" / "hpf_warm", Hochbaum's pseudoflow without and with it; the first one's
/// labels are the reference of differing_from_ours).
FlowComparison compareMaxFlow(const FlowNetworkData& network, int repeat, int slow_repeat,
                              const std::vector<std::string>& solvers);
std::vector<std::string> allFlowSolvers();

/// `grabcut3d_bench flow FILE...`: the solvers on saved networks (saveFlowNetwork).
int runFlowFiles(const std::vector<std::string>& arguments);

}  // namespace grabcut3d::bench
