// grabcut3d_bench (issue 5): its subcommands. `scale` times ours against a paper-faithful
// baseline and the max-flow solvers on generated scenes (scale.cpp), `plot` draws the plot of
// its bench.json, `ply-load` and `oni-playback` compare our PLY reader and recording playback
// with PCL's (ply_load.h, oni_playback.h). See docs/benchmarks.md.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>

#include "clouds.h"
#include "command_line.h"
#include "commands.h"
#include "flow_compare.h"
#include "frames.h"
#include "normal_filter_bench.h"
#include "grabcut3d/algorithm/error.h"
#include "oni_playback.h"
#include "ply_load.h"
#include "report.h"

namespace grabcut3d::bench {

namespace po = boost::program_options;

std::vector<Size> parseSizes(const std::string& text, const std::string& what) {
  std::vector<Size> sizes;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item.empty()) continue;
    double scale = 1.0;
    std::string number = item;
    const char suffix = item.back();
    if (suffix == 'k' || suffix == 'K') scale = 1e3, number.pop_back();
    if (suffix == 'm' || suffix == 'M') scale = 1e6, number.pop_back();
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != number.size() || value <= 0)
      throw Error(what + ": '" + item + "' is not a size (e.g. 362k or 1M)");
    sizes.push_back({item, static_cast<std::int64_t>(value * scale + 0.5)});
  }
  if (sizes.empty()) throw Error(what + ": no sizes");
  return sizes;
}

namespace {

int runPlot(const std::vector<std::string>& arguments) {
  std::string report_path, out = "bench_out";
  po::options_description options(
      "usage: grabcut3d_bench plot BENCH.json [--out DIR]\n\nDraws the plot of a bench.json "
      "(written by grabcut3d_bench scale) into DIR/bench.png.\nRun it under `xvfb-run -a` (VTK "
      "charts need a display).\n\noptions");
  options.add_options()("help,h", "show this help")("report", po::value(&report_path)->required(),
                                                    "the bench.json to draw (also positional)")(
      "out", po::value(&out)->default_value(out), "output folder for bench.png");
  po::positional_options_description positional;
  positional.add("report", 1);
  if (!apps::parseArguments(options, arguments, positional)) return 0;
  std::filesystem::create_directories(out);
  std::ifstream file(report_path);
  if (!file) throw Error(report_path + ": cannot be read");
  const nlohmann::json report = nlohmann::json::parse(file);
  std::string message;
  const bool ok = writePlot(report, out + "/bench.png", message);
  std::cerr << message << "\n";
  return ok ? 0 : 1;
}

int runPlyLoad(const std::vector<std::string>& arguments) {
  std::string sizes_text, out = "bench_out";
  int repeat = 3, seed = 1;
  po::options_description options(
      "usage: grabcut3d_bench ply-load SIZES [--repeat N] [--seed N] [--out DIR]\n\nCompares "
      "pcl::PLYReader with the direct binary PLY reader on generated scenes of SIZES faces\n"
      "(comma-separated, k = 1e3, M = 1e6, e.g. 1M,10M), written to DIR and removed "
      "afterwards;\nthe table goes to DIR/ply_load.md.\n\noptions");
  options.add_options()("help,h", "show this help")("sizes", po::value(&sizes_text)->required(),
                                                    "the scene sizes (also positional)")(
      "repeat", po::value(&repeat)->default_value(repeat), "repetitions of every read")(
      "seed", po::value(&seed)->default_value(seed), "generator seed")(
      "out", po::value(&out)->default_value(out), "output folder");
  po::positional_options_description positional;
  positional.add("sizes", 1);
  if (!apps::parseArguments(options, arguments, positional)) return 0;
  if (repeat < 1) throw Error("--repeat must be at least 1");
  std::vector<std::pair<std::string, std::int64_t>> sizes;
  for (const Size& size : parseSizes(sizes_text, "SIZES"))
    sizes.emplace_back(size.label, size.faces);
  std::filesystem::create_directories(out);
  return benchPlyLoad(sizes, repeat, static_cast<std::uint32_t>(seed), out) ? 0 : 1;
}

int runOniPlayback(const std::vector<std::string>& arguments) {
  std::string recording, out = "bench_out";
  int repeat = 3;
  po::options_description options(
      "usage: grabcut3d_bench oni-playback REC.oni [--repeat N] [--out DIR]\n\nCompares "
      "playOpenNI2 with pcl::io::OpenNI2Grabber reading the recording REC.oni (e.g. one\n"
      "made by grabcut3d generate --frames 30 --oni); the table goes to "
      "DIR/oni_playback.md.\n\noptions");
  options.add_options()("help,h", "show this help")("recording", po::value(&recording)->required(),
                                                    "the .oni recording (also positional)")(
      "repeat", po::value(&repeat)->default_value(repeat), "plays with each reader")(
      "out", po::value(&out)->default_value(out), "output folder");
  po::positional_options_description positional;
  positional.add("recording", 1);
  if (!apps::parseArguments(options, arguments, positional)) return 0;
  if (repeat < 1) throw Error("--repeat must be at least 1");
  std::filesystem::create_directories(out);
  return benchOniPlayback(recording, repeat, out) ? 0 : 1;
}

int runFrames(const std::vector<std::string>& arguments) {
  std::string folder = "../shared/datasets/osd", out = "bench_out";
  int repeat = 5, max_frames = 0;
  po::options_description options(
      "usage: grabcut3d_bench frames [OSD_DIR] [--repeat N] [--frames N] [--out DIR]\n\nPer "
      "object on the OSD Kinect frames of OSD_DIR (default ../shared/datasets/osd), the eval's\n"
      "box: a frame and its box to a pixel mask by segmentOrganizedFrame, by today's whole-frame\n"
      "path (organizedPolygonMesh + GrabCut3DMesh) and by PCL's LCCP on the box crop, N runs\n"
      "each, interleaved; medians and ratios from the same run go to DIR/frames.md. Exits 1\n"
      "if the labels of the first two differ on an object.\n\noptions");
  options.add_options()("help,h", "show this help")(
      "data", po::value(&folder)->default_value(folder), "the OSD folder (also positional)")(
      "repeat", po::value(&repeat)->default_value(repeat), "runs per object and path")(
      "frames", po::value(&max_frames)->default_value(max_frames),
      "only the first N frames (0: all)")("out", po::value(&out)->default_value(out),
                                          "output folder");
  po::positional_options_description positional;
  positional.add("data", 1);
  if (!apps::parseArguments(options, arguments, positional)) return 0;
  if (repeat < 1) throw Error("--repeat must be at least 1");
  return benchFrames(folder, repeat, max_frames, out) ? 0 : 1;
}

int runNormalFilter(const std::vector<std::string>& arguments) {
  std::string sizes = "10k,20k,50k,200k,1M", out = "bench_out";
  int repeat = 5;
  po::options_description options(
      "usage: grabcut3d_bench normal-filter [--sizes LIST] [--repeat N] [--out DIR]\n\nThe "
      "normal filter (64 passes) on the face graph of a generated scene of each size, on one\n"
      "thread and on two, interleaved; medians and their ratio go to DIR/normal_filter.md.\n"
      "Exits 1 if the two give different normals.\n\noptions");
  options.add_options()("help,h", "show this help")(
      "sizes", po::value(&sizes)->default_value(sizes), "scene sizes in faces (k, M)")(
      "repeat", po::value(&repeat)->default_value(repeat), "runs per size and thread count")(
      "out", po::value(&out)->default_value(out), "output folder");
  if (!apps::parseArguments(options, arguments)) return 0;
  if (repeat < 1) throw Error("--repeat must be at least 1");
  std::vector<std::int64_t> faces;
  for (const Size& size : parseSizes(sizes, "--sizes")) faces.push_back(size.faces);
  std::filesystem::create_directories(out);
  return benchNormalFilter(faces, repeat, out) ? 0 : 1;
}

int runClouds(const std::vector<std::string>& arguments) {
  std::string folder = "../shared/datasets/osd", out = "bench_out";
  int max_frames = 0;
  po::options_description options(
      "usage: grabcut3d_bench clouds [OSD_DIR] [--frames N] [--out DIR]\n\nGrabCut3DCloud on "
      "the OSD frames of OSD_DIR (default ../shared/datasets/osd) taken as\nunorganized clouds, "
      "each object's eval box: the box region's graph against the whole cloud's\ngraph, the "
      "table to DIR/clouds.md. Exits 1 if the two give different points on an object.\n\n"
      "options");
  options.add_options()("help,h", "show this help")(
      "data", po::value(&folder)->default_value(folder), "the OSD folder (also positional)")(
      "frames", po::value(&max_frames)->default_value(max_frames),
      "only the first N frames (0: all)")("out", po::value(&out)->default_value(out),
                                          "output folder");
  po::positional_options_description positional;
  positional.add("data", 1);
  if (!apps::parseArguments(options, arguments, positional)) return 0;
  return benchClouds(folder, max_frames, out) ? 0 : 1;
}

}  // namespace

}  // namespace grabcut3d::bench

int main(int argc, char** argv) {
  using namespace grabcut3d::bench;
  return grabcut3d::apps::runCommands(
      "grabcut3d_bench", "Benchmarks of grabcut3d (issue 5, docs/benchmarks.md).",
      {{"scale",
        "ours against the paper-faithful baseline and the max-flow solvers, 10k to 10M faces",
        runScale},
       {"plot", "draw the plot of an existing bench.json", runPlot},
       {"ply-load", "pcl::PLYReader against the direct binary PLY reader", runPlyLoad},
       {"oni-playback", "playOpenNI2 against pcl::io::OpenNI2Grabber on one .oni recording",
        runOniPlayback},
       {"flow", "the max-flow solvers on networks saved by scale --save-networks", runFlowFiles},
       {"frames", "OSD frames: box to labels by segmentOrganizedFrame, today's path and PCL's LCCP",
        runFrames},
       {"clouds",
        "OSD frames as unorganized clouds: the box region's graph against the whole one's",
        runClouds},
       {"normal-filter", "the normal filter on one thread against two", runNormalFilter}},
      argc, argv);
}
