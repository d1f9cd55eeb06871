#include "flow_compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <type_traits>

#include <boost/program_options.hpp>

#include <pcl/segmentation/grabcut_segmentation.h>

#include "boost_flow.h"
#include "command_line.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/hpf_max_flow.h"
#include "grabcut3d/algorithm/ibfs_max_flow.h"
#include "grabcut3d/algorithm/max_flow.h"
#include "measure.h"
#include "report.h"

namespace grabcut3d::bench {

FlowNetworkData firstIterationNetwork(const MeshArrays& mesh,
                                      const std::vector<Eigen::Vector3d>& centroids,
                                      const std::vector<BoxPrompt>& boxes,
                                      const Parameters& parameters) {
  const std::vector<std::uint8_t> inside = insideAllFrusta(centroids, boxes);
  const std::vector<std::int32_t> region = faceRegion(mesh, inside);
  const SurfaceGraph graph = buildFaceGraph(mesh, region);
  std::vector<std::uint8_t> foreground(region.size());
  for (std::size_t k = 0; k < region.size(); ++k) foreground[k] = inside[region[k]];
  const EdgeWeights weights = computeEdgeWeights(graph, parameters, foreground);
  const DataTerm data = computeDataTerm(graph, weights, foreground, parameters);

  return FlowNetwork(graph, weights, foreground, parameters.energy).arrays(data, foreground);
}

namespace {

bool print_statistics = false;  // IBFS's and HPF's counters on stderr (the flow subcommand)

template <typename Build, typename Solve, typename Side>
SolverRuns time(const std::string& name, int repeat, int nodes, Build&& build, Solve&& solve,
                Side&& side) {
  SolverRuns runs;
  runs.name = name;
  for (int r = 0; r < repeat; ++r) {
    Stopwatch watch;
    auto solver = build();
    runs.build_seconds.push_back(watch.lap());
    runs.flow = solve(*solver);
    runs.solve_seconds.push_back(watch.lap());
    if (r == 0) {
      runs.source_side = 0;
      for (int v = 0; v < nodes; ++v) runs.source_side += side(*solver, v) ? 1 : 0;
    }
    releaseFreeMemory();
  }
  return runs;
}

}  // namespace

FlowComparison compareMaxFlow(const FlowNetworkData& network, int repeat, int slow_repeat) {
  return compareMaxFlow(network, repeat, slow_repeat, allFlowSolvers());
}

std::vector<std::string> allFlowSolvers() {
  return {"ours", "ours_warm", "ibfs_warm", "boost_bk", "pcl_bk"};
}

FlowComparison compareMaxFlow(const FlowNetworkData& network, int repeat, int slow_repeat,
                              const std::vector<std::string>& solvers) {
  FlowComparison comparison;
  comparison.nodes = network.nodes;
  comparison.edges = static_cast<std::int64_t>(network.tail.size());
  const std::size_t m = network.tail.size();
  if (solvers.empty()) throw std::invalid_argument("compareMaxFlow: no solver");
  // The first solver's labels are the reference the others are compared with.
  std::vector<std::uint8_t> reference;
  auto finish = [&](const std::vector<std::uint8_t>& labels) {
    SolverRuns& runs = comparison.solvers.back();
    if (reference.empty()) reference = labels;
    for (int v = 0; v < network.nodes; ++v) runs.differing_from_ours += labels[v] != reference[v];
    runs.cut = cutCapacity(network, labels);
  };

  // Either solver loaded with the network alike (they share MaxFlow's interface).
  auto build = [&network, m](auto solver, bool warm) {
    using Solver = typename decltype(solver)::type;
    return [&network, m, warm]() {
      auto flow = std::make_unique<Solver>(network.nodes);
      flow->reserveEdges(m);
      for (std::size_t e = 0; e < m; ++e)
        flow->addEdge(network.tail[e], network.head[e], network.capacity[e], network.capacity[e]);
      for (int v = 0; v < network.nodes; ++v)
        flow->setTerminalCapacities(v, network.source[v], network.sink[v]);
      if (warm) flow->setWarmStart(network.warm_order, network.warm_downhill);
      return flow;
    };
  };
  auto build_ours = [&](bool warm) { return build(std::common_type<MaxFlow>(), warm); };
  auto build_ibfs = [&](bool warm) { return build(std::common_type<IbfsMaxFlow>(), warm); };
  auto build_hpf = [&](bool warm) { return build(std::common_type<HpfMaxFlow>(), warm); };
  std::vector<std::uint8_t> labels(network.nodes);
  auto solve = [](auto& flow) { return flow.solve(); };
  auto side = [&labels](auto& flow, int v) {
    labels[v] = flow.isSourceSide(v);
    return labels[v] != 0;
  };

  for (const std::string& name : solvers) {
    if (name == "ours" || name == "ours_warm") {
      comparison.solvers.push_back(
          time(name, repeat, network.nodes, build_ours(name == "ours_warm"), solve, side));
    } else if (name == "ibfs" || name == "ibfs_warm") {
      comparison.solvers.push_back(time(
          name, repeat, network.nodes, build_ibfs(name == "ibfs_warm"),
          [](IbfsMaxFlow& flow) {
            const double value = flow.solve();
            const auto& s = flow.statistics();
            if (print_statistics)
              std::cerr << "ibfs: " << s.waves << " waves, " << s.passes << " passes, "
                        << s.augmentations << " augmentations over " << s.path_arcs << " arcs, "
                        << s.orphans << " orphans, " << s.relabels << " relabels, " << s.freed
                        << " freed, " << s.sink_roots << " source roots turned sink roots\n";
            return value;
          },
          side));
    } else if (name == "hpf" || name == "hpf_warm") {
      comparison.solvers.push_back(time(
          name, repeat, network.nodes, build_hpf(name == "hpf_warm"),
          [](HpfMaxFlow& flow) {
            const double value = flow.solve();
            const auto& s = flow.statistics();
            if (print_statistics)
              std::cerr << "hpf: " << s.waves << " waves, " << s.global_relabels
                        << " global relabels, " << s.roots_processed << " roots processed, "
                        << s.mergers << " mergers, " << s.push_arcs << " push arcs, " << s.splits
                        << " splits, " << s.relabels << " relabels, " << s.arc_scans
                        << " arc scans, " << s.gaps << " gap\n";
            return value;
          },
          side));
    } else if (name == "boost_bk") {
      comparison.solvers.push_back(time(
          name, slow_repeat, network.nodes,
          [&]() {
            auto graph = std::make_unique<BoostFlowGraph>(network.nodes);
            for (std::size_t e = 0; e < m; ++e)
              graph->addEdge(network.tail[e], network.head[e], network.capacity[e]);
            for (int v = 0; v < network.nodes; ++v)
              graph->setTerminals(v, network.source[v], network.sink[v]);
            return graph;
          },
          [](BoostFlowGraph& graph) { return graph.solve(); },
          [&](BoostFlowGraph& graph, int v) {
            labels[v] = graph.sourceSide(v);
            return labels[v] != 0;
          }));
    } else if (name == "pcl_bk") {
      using PclBK = pcl::segmentation::grabcut::BoykovKolmogorov;
      comparison.solvers.push_back(time(
          name, slow_repeat, network.nodes,
          [&]() {
            auto bk = std::make_unique<PclBK>(network.nodes);
            bk->addNodes(network.nodes);
            for (std::size_t e = 0; e < m; ++e)
              bk->addEdge(network.tail[e], network.head[e], network.capacity[e],
                          network.capacity[e]);
            for (int v = 0; v < network.nodes; ++v) {
              bk->addSourceEdge(v, network.source[v]);
              bk->addTargetEdge(v, network.sink[v]);
            }
            return bk;
          },
          [](PclBK& bk) { return bk.solve(); },
          [&](PclBK& bk, int v) {
            labels[v] = bk.inSourceTree(v);
            return labels[v] != 0;
          }));
    } else {
      throw std::invalid_argument("compareMaxFlow: unknown solver " + name);
    }
    finish(labels);
  }
  const double reference_cut = comparison.solvers.front().cut;

  auto relative = [](double a, double b) {
    return std::abs(a - b) / std::max(std::max(std::abs(a), std::abs(b)), 1e-300);
  };
  const double reference_flow = comparison.solvers.front().flow;
  double worst_flow_to_cut = 0.0;
  for (const SolverRuns& runs : comparison.solvers) {
    comparison.max_relative_flow_difference =
        std::max(comparison.max_relative_flow_difference, relative(runs.flow, reference_flow));
    comparison.max_relative_cut_difference =
        std::max(comparison.max_relative_cut_difference, relative(runs.cut, reference_cut));
    worst_flow_to_cut = std::max(worst_flow_to_cut, relative(runs.flow, runs.cut));
  }
  if (!(comparison.max_relative_cut_difference <= 1e-9)) {
    throw std::runtime_error("max-flow: the solvers' cuts differ in capacity (relative " +
                             std::to_string(comparison.max_relative_cut_difference) +
                             "): one of them is not a minimum cut");
  }
  if (!(worst_flow_to_cut <= 1e-6)) {
    throw std::runtime_error("max-flow: a solver's flow value is " +
                             std::to_string(worst_flow_to_cut) +
                             " (relative) off the capacity of its own cut");
  }
  return comparison;
}

}  // namespace grabcut3d::bench

namespace grabcut3d::bench {

namespace po = boost::program_options;

namespace {

constexpr char kFlowMagic[8] = {'G', 'C', '3', 'D', 'F', 'L', 'O', 'W'};
constexpr std::uint32_t kFlowVersion = 1;

template <typename T>
void writeArray(std::ofstream& out, const std::vector<T>& values) {
  const std::uint64_t n = values.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(values.data()),
            static_cast<std::streamsize>(n * sizeof(T)));
}

template <typename T>
std::vector<T> readArray(std::ifstream& in, std::uint64_t limit, const std::string& path) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || n > limit) throw std::runtime_error(path + ": not a flow network file");
  std::vector<T> values(n);
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) throw std::runtime_error(path + ": truncated");
  return values;
}

}  // namespace

void saveFlowNetwork(const FlowNetworkData& network, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out.write(kFlowMagic, sizeof kFlowMagic);
  out.write(reinterpret_cast<const char*>(&kFlowVersion), sizeof kFlowVersion);
  const std::int32_t nodes = network.nodes;
  out.write(reinterpret_cast<const char*>(&nodes), sizeof nodes);
  writeArray(out, network.tail);
  writeArray(out, network.head);
  writeArray(out, network.capacity);
  writeArray(out, network.source);
  writeArray(out, network.sink);
  writeArray(out, network.warm_order);
  writeArray(out, network.warm_downhill);
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

FlowNetworkData loadFlowNetwork(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  char magic[sizeof kFlowMagic];
  std::uint32_t version = 0;
  std::int32_t nodes = -1;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&version), sizeof version);
  in.read(reinterpret_cast<char*>(&nodes), sizeof nodes);
  if (!in || !std::equal(magic, magic + sizeof magic, kFlowMagic) || version != kFlowVersion ||
      nodes < 0) {
    throw std::runtime_error(path + ": not a flow network file (version 1)");
  }
  FlowNetworkData network;
  network.nodes = nodes;
  const std::uint64_t limit = std::uint64_t(1) << 32;
  network.tail = readArray<int>(in, limit, path);
  network.head = readArray<int>(in, limit, path);
  network.capacity = readArray<double>(in, limit, path);
  network.source = readArray<double>(in, limit, path);
  network.sink = readArray<double>(in, limit, path);
  network.warm_order = readArray<int>(in, limit, path);
  network.warm_downhill = readArray<int>(in, limit, path);
  const std::size_t n = static_cast<std::size_t>(nodes), m = network.tail.size();
  bool ok = network.head.size() == m && network.capacity.size() == m &&
            network.source.size() == n && network.sink.size() == n &&
            (network.warm_order.empty() || network.warm_downhill.size() == n);
  for (std::size_t e = 0; ok && e < m; ++e) {
    ok = network.tail[e] >= 0 && network.tail[e] < nodes && network.head[e] >= 0 &&
         network.head[e] < nodes;
  }
  if (!ok) throw std::runtime_error(path + ": inconsistent flow network");
  return network;
}

int runFlowFiles(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  std::string solver_list;
  int repeat = 3;
  for (const std::string& s : allFlowSolvers()) solver_list += (solver_list.empty() ? "" : ",") + s;
  po::options_description options(
      "usage: grabcut3d_bench flow FILE... [--solvers LIST] [--repeat N]\n\nTimes the max-flow "
      "solvers on networks saved by `scale --save-networks DIR`, checks that their cuts are "
      "minimum (as scale does) and prints one table row per file.\n\noptions");
  options.add_options()("help,h", "show this help")(
      "files", po::value(&files)->required()->multitoken(), "network files (also positional)")(
      "solvers", po::value(&solver_list)->default_value(solver_list),
      "comma-separated solvers (also ibfs, hpf, hpf_warm); the first is the reference of 'nodes on "
      "another side'")("repeat", po::value(&repeat)->default_value(repeat),
                       "repetitions of every solver");
  po::positional_options_description positional;
  positional.add("files", -1);
  if (!apps::parseArguments(options, arguments, positional)) return 0;
  if (repeat < 1) throw Error("--repeat must be at least 1");
  print_statistics = true;
  std::vector<std::string> solvers;
  for (std::size_t begin = 0; begin <= solver_list.size();) {
    const std::size_t end = std::min(solver_list.find(',', begin), solver_list.size());
    if (end > begin) solvers.push_back(solver_list.substr(begin, end - begin));
    begin = end + 1;
  }
  std::cout << "| network | nodes | edges |";
  for (const std::string& s : solvers) std::cout << " " << s << " build / solve ms |";
  std::cout << " solve: " << solvers.front()
            << " / others | nodes on another side |\n|---|---:|---:|";
  for (std::size_t k = 0; k < solvers.size() + 2; ++k) std::cout << "---:|";
  std::cout << "\n";
  for (const std::string& file : files) {
    const FlowNetworkData network = loadFlowNetwork(file);
    {
      std::int64_t excess = 0, deficit = 0;
      double excess_sum = 0, deficit_sum = 0, arc_sum = 0;
      for (int v = 0; v < network.nodes; ++v) {
        const double d = network.source[v] - network.sink[v];
        if (d > 0) ++excess, excess_sum += d;
        if (d < 0) ++deficit, deficit_sum -= d;
      }
      for (double c : network.capacity) arc_sum += c;
      std::cerr << file << ": " << excess << " nodes with excess (sum " << excess_sum << "), "
                << deficit << " with a deficit (sum " << deficit_sum << "), links sum " << arc_sum
                << "\n";
    }
    const FlowComparison c = compareMaxFlow(network, repeat, repeat, solvers);
    std::cout << "| " << std::filesystem::path(file).filename().string() << " | " << network.nodes
              << " | " << network.tail.size() << " |";
    for (const SolverRuns& runs : c.solvers) {
      std::cout << " " << fixed(summarise(runs.build_seconds).min * 1e3, 1) << " / "
                << fixed(summarise(runs.solve_seconds).min * 1e3, 1) << " |";
    }
    const double first = summarise(c.solvers.front().solve_seconds).min;
    std::cout << " ";
    for (std::size_t k = 1; k < c.solvers.size(); ++k) {
      std::cout << (k > 1 ? ", " : "")
                << fixed(first / summarise(c.solvers[k].solve_seconds).min, 2);
    }
    std::cout << " |";
    for (std::size_t k = 1; k < c.solvers.size(); ++k)
      std::cout << (k > 1 ? ", " : " ") << c.solvers[k].differing_from_ours;
    std::cout << " |\n" << std::flush;
  }
  return 0;
}

}  // namespace grabcut3d::bench
