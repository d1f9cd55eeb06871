// grabcut3d_bench scale (issue 5): for generated scenes of 10k to 10M faces and object 1's tight
// and loose boxes (and, on large scenes, a small box of about 20k faces and a huge one of about
// 3M), times every stage of GrabCut3DMesh against a paper-faithful baseline built from VTK and
// Boost (baseline.h), on the same input and the same energy; measures the working memory; and
// times our max-flow against Boost's and PCL's Boykov-Kolmogorov on the very same networks.
// Writes bench.md, bench.json and bench.png to --out. See docs/benchmarks.md.

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <pcl/PointIndices.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <boost/program_options.hpp>

#include "baseline.h"
#include "command_line.h"
#include "commands.h"
#include "flow_compare.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/mesh/box_region.h"
#include "grabcut3d/mesh/grabcut3d_mesh.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "grabcut3d/mesh/mesh_view.h"
#include "grabcut3d/synthetic/synthetic_scene.h"
#include "measure.h"
#include "report.h"

namespace grabcut3d::bench {

namespace po = boost::program_options;

namespace {

// Every page of the mesh's arrays, as a process that had just loaded it would have them.
void touchMesh(vtkPolyData* polydata, const pcl::PolygonMesh* mesh) {
  auto touch_array = [](vtkDataArray* array) {
    if (array)
      touchPages(array->GetVoidPointer(0),
                 static_cast<std::size_t>(array->GetDataSize()) * array->GetDataTypeSize());
  };
  touch_array(polydata->GetPoints()->GetData());
  touch_array(polydata->GetPolys()->GetOffsetsArray());
  touch_array(polydata->GetPolys()->GetConnectivityArray());
  if (mesh) {
    touchPages(mesh->cloud.data.data(), mesh->cloud.data.size());
    touchPages(mesh->polygons.data(), mesh->polygons.size() * sizeof(pcl::Vertices));
    for (const pcl::Vertices& polygon : mesh->polygons)
      touchPages(polygon.vertices.data(), polygon.vertices.size() * sizeof(std::uint32_t));
  }
}

// The 1, 5 and 15 minute load averages: other work on the machine (builds) shows here.
std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  file >> one >> five >> fifteen;
  std::ostringstream text;
  text << one << " " << five << " " << fifteen;
  return text.str();
}

nlohmann::json describeMachine() {
  nlohmann::json machine;
  machine["nproc"] = static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      machine["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  }
  std::ifstream meminfo("/proc/meminfo");
  while (std::getline(meminfo, line)) {
    if (line.rfind("MemTotal:", 0) == 0) {
      std::istringstream fields(line.substr(9));
      double kib = 0;
      fields >> kib;
      std::ostringstream text;
      text.precision(3);
      text << kib / 1024.0 / 1024.0 << " GiB";
      machine["memory"] = text.str();
    }
  }
  utsname name{};
  if (::uname(&name) == 0) machine["kernel"] = std::string(name.sysname) + " " + name.release;
  machine["vtk_smp_backend_measured"] = vtkSMPTools::GetBackend();
  machine["load_average_at_start"] = loadAverage();
  return machine;
}

void writeOutputs(const std::vector<CaseRecord>& records, const nlohmann::json& machine,
                  const std::string& out, bool plot, bool print) {
  const nlohmann::json json = toJson(records, machine);
  const std::string markdown = toMarkdown(records, machine);
  writeTextFileAtomically(out + "/bench.json", json.dump(2) + "\n");
  writeTextFileAtomically(out + "/bench.md", markdown);
  if (print) std::cout << "\n" << markdown << std::flush;
  if (plot) {
    std::string message;
    writePlot(json, out + "/bench.png", message);
    std::cerr << message << "\n";
  }
}

// `box` with its rectangle scaled by `scale` about its centre.
BoxPrompt scaledBox(const BoxPrompt& box, double scale) {
  BoxPrompt scaled = box;
  const double u = 0.5 * (box.rect.u_min + box.rect.u_max),
               v = 0.5 * (box.rect.v_min + box.rect.v_max);
  const double half_width = 0.5 * scale * (box.rect.u_max - box.rect.u_min);
  const double half_height = 0.5 * scale * (box.rect.v_max - box.rect.v_min);
  scaled.rect = {u - half_width, v - half_height, u + half_width, v + half_height};
  return scaled;
}

// `box` scaled about its centre until it holds about `faces` faces (bisection on the scale,
// counting F with the core's frustum test; untimed), the rectangle kept inside the image: the
// small prompt of the 10M target (a scale below 1) and the huge one of issue 7 (above 1).
BoxPrompt boxHolding(const MeshArrays& mesh, const BoxPrompt& box, std::int64_t faces) {
  const MeshView view = viewOfMeshArrays(mesh);
  const VertexScan scan = scanVertices(view);
  auto scaled = [&](double scale) {
    BoxPrompt b = scaledBox(box, scale);
    b.rect.u_min = std::max(b.rect.u_min, 0.0);
    b.rect.v_min = std::max(b.rect.v_min, 0.0);
    b.rect.u_max = std::min(b.rect.u_max, double(b.camera.width));
    b.rect.v_max = std::min(b.rect.v_max, double(b.camera.height));
    return b;
  };
  auto count = [&](double scale) {
    return static_cast<std::int64_t>(facesInsideAllFrusta(view, scan, {scaled(scale)}).size());
  };
  double low = 0.0, high = 1.0;
  // Large enough to cover the whole image from any rectangle inside it.
  const double widest =
      2.0 * std::max(double(box.camera.width) / (box.rect.u_max - box.rect.u_min),
                     double(box.camera.height) / (box.rect.v_max - box.rect.v_min));
  while (high < widest && count(high) < faces) low = high, high = std::min(2.0 * high, widest);
  for (int step = 0; step < 30 && high - low > 1e-4; ++step) {
    const double middle = 0.5 * (low + high);
    (count(middle) < faces ? low : high) = middle;
  }
  return scaled(high);
}

std::int64_t countDifferences(const std::vector<std::int32_t>& a,
                              const std::vector<std::int32_t>& b, double& iou) {
  std::vector<std::int32_t> common, either;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(either));
  iou = either.empty() ? 1.0 : double(common.size()) / double(either.size());
  return static_cast<std::int64_t>(either.size() - common.size());
}

}  // namespace

int runScale(const std::vector<std::string>& arguments) {
  std::string sizes_text = "10k,100k,362k,1M,3M,10M", out = "bench_out", input = "vtk",
              save_networks;
  int repeat = 3, big_repeat = 1, seed = 1;
  std::int64_t small_box_faces = 20000, huge_box_faces = 3000000;
  double big_from = 3e6;
  int ibfs_from_nodes = Parameters().max_flow.ibfs_from_nodes;
  int hpf_from_nodes = Parameters().max_flow.hpf_from_nodes;
  bool quick = false, no_baseline = false, no_flow = false, no_plot = false, no_touch = false,
       fixed_mmap_threshold = false;
  po::options_description options(
      "usage: grabcut3d_bench scale [--sizes LIST | --quick] [--repeat N] [--big-repeat N] "
      "[--out DIR]\n\nScenes from the synthetic generator (object 1's tight and loose boxes); "
      "ours, the paper-faithful baseline and the max-flow solvers side by side.\nRun it under "
      "`xvfb-run -a` for the plot (VTK charts need a display).\n\noptions");
  options.add_options()("help,h", "show this help")(
      "sizes", po::value(&sizes_text)->default_value(sizes_text),
      "scene sizes in faces, comma-separated (k = 1e3, M = 1e6)")("quick", po::bool_switch(&quick),
                                                                  "only 10k,100k,362k")(
      "repeat", po::value(&repeat)->default_value(repeat), "repetitions of every measurement")(
      "big-repeat", po::value(&big_repeat)->default_value(big_repeat),
      "repetitions of the baseline and of Boost's and PCL's max-flow on scenes of --big-from "
      "faces or more (ours always gets --repeat)")(
      "big-from", po::value(&big_from)->default_value(big_from), "see --big-repeat")(
      "seed", po::value(&seed)->default_value(seed), "generator seed")(
      "small-box-faces", po::value(&small_box_faces)->default_value(small_box_faces),
      "also run a 'small' box (object 1's tight box shrunk about its centre to hold about this "
      "many faces) on every scene whose tight box holds more than twice as many; 0: never")(
      "huge-box-faces", po::value(&huge_box_faces)->default_value(huge_box_faces),
      "also run a 'huge' box (object 1's loose box grown about its centre to hold about this "
      "many faces) on every scene of more than twice as many faces, ours only: a frustum "
      "holding millions of faces must still finish; 0: never")(
      "input", po::value(&input)->default_value(input),
      "what ours is given: vtk (the same vtkPolyData as the baseline) or pcl (a "
      "pcl::PolygonMesh)")("out", po::value(&out)->default_value(out),
                           "output folder for bench.md, bench.json, bench.png")(
      "no-baseline", po::bool_switch(&no_baseline), "skip the baseline pipeline")(
      "no-flow", po::bool_switch(&no_flow), "skip the max-flow comparison")(
      "hpf-from-nodes", po::value(&hpf_from_nodes)->default_value(hpf_from_nodes),
      "ours: max_flow.hpf_from_nodes (networks of at least this many nodes are cut by HPF)")(
      "ibfs-from-nodes", po::value(&ibfs_from_nodes)->default_value(ibfs_from_nodes),
      "ours: max_flow.ibfs_from_nodes (networks of at least this many nodes, but fewer than "
      "--hpf-from-nodes, are cut by IBFS, smaller ones by BK)")(
      "save-networks", po::value(&save_networks),
      "write every case's first-iteration flow network (the huge box's too) to "
      "DIR/SIZE_BOX.flow, for `grabcut3d_bench flow`")("no-plot", po::bool_switch(&no_plot),
                                                       "do not draw the plot")(
      "fixed-mmap-threshold", po::bool_switch(&fixed_mmap_threshold),
      "fix glibc's mmap threshold at 256 KiB (every large block a fresh mapping, never reused) "
      "instead of glibc's default dynamic one, which a user's process has")(
      "no-touch", po::bool_switch(&no_touch),
      "do not touch the mesh's pages in each child before the timer (then every run also pays "
      "the first access of a forked process to each inherited page)");
  if (!apps::parseArguments(options, arguments)) return 0;
  if (repeat < 1 || big_repeat < 1) throw Error("--repeat and --big-repeat must be at least 1");
  if (input != "vtk" && input != "pcl") throw Error("--input: vtk or pcl");
  std::filesystem::create_directories(out);

  const std::vector<Size> sizes = parseSizes(quick ? "10k,100k,362k" : sizes_text, "--sizes");
  if (fixed_mmap_threshold) configureAllocator();
  const bool peak_ok = peakResetWorks();
  std::cerr << "peak-RSS reset via /proc/self/clear_refs: " << (peak_ok ? "works" : "NOT working")
            << "\n";
  if (!peak_ok) throw Error("cannot measure the working memory: clear_refs does not reset VmHWM");
  const std::string generator_backend = vtkSMPTools::GetBackend();
  vtkSMPTools::SetBackend("Sequential");  // everything measured runs on one thread
  nlohmann::json machine = describeMachine();
  vtkSMPTools::SetBackend(generator_backend.c_str());
  machine["command"] = [&] {
    std::string command = "grabcut3d_bench scale";
    for (const std::string& argument : arguments) command += " " + argument;
    return command;
  }();
  machine["input"] = input;
  machine["fixed_mmap_threshold"] = fixed_mmap_threshold;
  machine["input_pages_touched_before_timing"] = !no_touch;

  Parameters parameters;  // the defaults: keep_largest_component on, for both pipelines
  parameters.max_flow.ibfs_from_nodes = ibfs_from_nodes;
  parameters.max_flow.hpf_from_nodes = hpf_from_nodes;
  {
    // Warm-up in this process, so that the children inherit resolved symbols and touched code
    // instead of paying for them inside the first timed stage.
    SyntheticSceneSpec spec;
    spec.target_faces = 4000;
    const SyntheticScene scene = generateSyntheticScene(spec);
    vtkSMPTools::SetBackend("Sequential");
    const vtkSmartPointer<vtkPolyData> polydata = polyDataFromArrays(scene.mesh);
    const std::vector<BoxPrompt> boxes = {scene.objects.at(0).loose_box};
    GrabCut3DMesh grabcut;
    grabcut.setInputPolyData(polyDataFromArrays(scene.mesh));
    grabcut.setBoxes(boxes);
    pcl::PointIndices object_faces;
    grabcut.segment(object_faces);
    runBaseline(polydata, boxes, parameters);
    compareMaxFlow(firstIterationNetwork(scene.mesh, faceCentroids(scene.mesh), boxes, parameters),
                   1, 1);
  }
  std::vector<CaseRecord> records;
  bool all_consistent = true;
  for (const Size& size : sizes) {
    Stopwatch watch;
    SyntheticSceneSpec spec;
    spec.target_faces = size.faces;
    spec.seed = static_cast<std::uint32_t>(seed);
    vtkSMPTools::SetBackend(generator_backend.c_str());
    SyntheticScene scene = generateSyntheticScene(spec);
    vtkSMPTools::SetBackend("Sequential");
    vtkSmartPointer<vtkPolyData> polydata = polyDataFromArrays(scene.mesh);
    pcl::PolygonMesh::Ptr pcl_mesh;
    if (input == "pcl")
      pcl_mesh = std::make_shared<pcl::PolygonMesh>(polygonMeshFromArrays(scene.mesh));
    const std::int64_t faces = scene.mesh.numFaces();
    std::cerr << "scene " << size.label << ": " << faces << " faces, generated in " << watch.lap()
              << " s\n";
    const bool big = double(faces) >= big_from;
    const int baseline_repeat = big ? std::min(repeat, big_repeat) : repeat;
    std::vector<Eigen::Vector3d> centroids;
    if (!no_flow || !save_networks.empty()) centroids = faceCentroids(scene.mesh);
    releaseFreeMemory();
    const std::int64_t rss_loaded = statusBytes("VmRSS");

    const SyntheticObject& object = scene.objects.at(0);
    std::vector<std::pair<std::string, BoxPrompt>> prompts = {{"tight", object.tight_box},
                                                              {"loose", object.loose_box}};
    if (small_box_faces > 0) {
      const MeshView view = viewOfMeshArrays(scene.mesh);
      const std::size_t tight_faces =
          facesInsideAllFrusta(view, scanVertices(view), {object.tight_box}).size();
      if (static_cast<std::int64_t>(tight_faces) > 2 * small_box_faces)
        prompts.emplace_back("small", boxHolding(scene.mesh, object.tight_box, small_box_faces));
    }
    if (huge_box_faces > 0 && faces > 2 * huge_box_faces)
      prompts.emplace_back("huge", boxHolding(scene.mesh, object.loose_box, huge_box_faces));
    for (const auto& [box_name, box] : prompts) {
      const std::vector<BoxPrompt> boxes = {box};
      // Millions of faces in the box: ours only (the baseline and Boost's max-flow would take
      // minutes, and the point is that ours finishes).
      const bool huge = box_name == "huge";
      CaseRecord record;
      record.size_label = size.label;
      record.faces = faces;
      record.box = box_name;
      record.rss_loaded = rss_loaded;
      std::vector<std::int32_t> ours_object, baseline_object;
      const std::function<void()> prepare_child = [&] {
        if (!no_touch) touchMesh(polydata, pcl_mesh.get());
      };
      for (int r = 0; r < repeat; ++r) {
        ChildRun run = runInChild(
            [&](Buffer& out) {
              Stopwatch total;
              GrabCut3DMesh grabcut;
              if (pcl_mesh)
                grabcut.setInputMesh(pcl_mesh);
              else
                grabcut.setInputPolyData(polydata);
              grabcut.setBoxes(boxes);
              grabcut.setParameters(parameters);
              pcl::PointIndices object_faces;
              grabcut.segment(object_faces);
              out.put<double>(total.lap());
              const SegmentationResult& result = grabcut.getResult();
              out.putStages(result.timings);
              out.put<int>(result.iterations);
              out.put<std::uint8_t>(result.converged);
              out.put<std::int64_t>(result.initial_foreground);
              std::vector<std::int32_t> indices(object_faces.indices.begin(),
                                                object_faces.indices.end());
              out.putVector(r == 0 ? indices : std::vector<std::int32_t>{});
            },
            prepare_child);
        record.ours_total.push_back(run.payload.get<double>());
        record.ours_cpu.push_back(run.cpu_seconds);
        record.ours_faults.push_back(double(run.page_faults));
        record.ours_stages.push_back(run.payload.getStages());
        record.iterations = run.payload.get<int>();
        record.converged = run.payload.get<std::uint8_t>();
        record.in_box = run.payload.get<std::int64_t>();
        if (r == 0) ours_object = run.payload.getVector<std::int32_t>();
        record.ours_peak = std::max(record.ours_peak, run.peak_working);

        if (no_baseline || huge || r >= baseline_repeat) continue;
        ChildRun base = runInChild(
            [&](Buffer& out) {
              Stopwatch total;
              const BaselineResult result = runBaseline(polydata, boxes, parameters);
              out.put<double>(total.lap());
              out.putStages(result.timings);
              out.put<int>(result.iterations);
              out.put<std::uint8_t>(result.converged);
              out.put<std::int64_t>(result.initial_foreground);
              out.put<double>(result.first_flow);
              out.putVector(r == 0 ? result.object : std::vector<std::int32_t>{});
            },
            prepare_child);
        record.baseline_total.push_back(base.payload.get<double>());
        record.baseline_cpu.push_back(base.cpu_seconds);
        record.baseline_faults.push_back(double(base.page_faults));
        record.baseline_stages.push_back(base.payload.getStages());
        record.baseline_iterations = base.payload.get<int>();
        record.baseline_converged = base.payload.get<std::uint8_t>();
        const std::int64_t baseline_in_box = base.payload.get<std::int64_t>();
        record.baseline_first_flow = base.payload.get<double>();
        if (r == 0) baseline_object = base.payload.getVector<std::int32_t>();
        record.baseline_peak = std::max(record.baseline_peak, base.peak_working);
        if (baseline_in_box != record.in_box) {
          std::cerr << "WARNING: the baseline's box holds " << baseline_in_box << " faces, ours "
                    << record.in_box << "\n";
          all_consistent = false;
        }
      }
      record.object_ours = static_cast<std::int64_t>(ours_object.size());
      record.object_baseline = static_cast<std::int64_t>(baseline_object.size());
      if (!no_baseline && !huge) {
        record.label_differences = countDifferences(ours_object, baseline_object, record.iou);
        if (record.label_differences > 0) {
          std::cerr << "NOTE: ours and the baseline differ in " << record.label_differences
                    << " faces (IoU " << record.iou << ")\n";
          if (record.iou < 0.999) all_consistent = false;
        }
      }
      if (!save_networks.empty()) {
        std::filesystem::create_directories(save_networks);
        saveFlowNetwork(firstIterationNetwork(scene.mesh, centroids, boxes, parameters),
                        save_networks + "/" + size.label + "_" + box_name + ".flow");
        releaseFreeMemory();
      }
      if (!no_flow && !huge) {
        const FlowNetworkData network =
            firstIterationNetwork(scene.mesh, centroids, boxes, parameters);
        record.flow = compareMaxFlow(network, repeat, big ? std::min(repeat, big_repeat) : repeat);
        record.has_flow = true;
        const double reference = record.flow.solvers.front().flow;
        if (!no_baseline && std::abs(record.baseline_first_flow - reference) >
                                1e-6 * std::max(1.0, std::abs(reference))) {
          std::cerr << "WARNING: the baseline's first flow " << record.baseline_first_flow
                    << " differs from the network's " << reference << "\n";
          all_consistent = false;
        }
        releaseFreeMemory();
      }
      const Summary o = summarise(record.ours_total), b = summarise(record.baseline_total);
      std::cerr << "  " << box_name << " box: " << record.in_box << " faces in the box, ours "
                << o.min * 1e3 << " ms, baseline " << b.min * 1e3 << " ms, " << record.iterations
                << " iterations, " << double(record.ours_peak) / double(faces) << " B/face\n";
      records.push_back(std::move(record));
      writeOutputs(records, machine, out, false, false);
    }
  }
  machine["load_average_at_end"] = loadAverage();
  writeOutputs(records, machine, out, !no_plot, true);
  if (!all_consistent) {
    std::cerr << "bench: ours and the baseline disagree (see the warnings above)\n";
    return 1;
  }
  return 0;
}

}  // namespace grabcut3d::bench
