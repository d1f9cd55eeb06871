// Records of grabcut3d_bench and their outputs: markdown, JSON, the plot.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flow_compare.h"
#include "measure.h"

namespace grabcut3d::bench {

/// One scene and one box.
struct CaseRecord {
  std::string size_label;  ///< the requested size, e.g. "362k"
  std::int64_t faces = 0;
  std::string box;  ///< "tight" or "loose"
  std::int64_t in_box = 0;
  std::int64_t object_ours = 0, object_baseline = 0;
  std::vector<StageTimings> ours_stages, baseline_stages;  ///< per repetition
  std::vector<double> ours_total, baseline_total;          ///< wall seconds per repetition
  std::vector<double> ours_cpu, baseline_cpu;              ///< CPU seconds per repetition
  std::vector<double> ours_faults, baseline_faults;        ///< minor page faults per repetition
  int iterations = 0, baseline_iterations = 0;
  bool converged = false, baseline_converged = false;
  std::int64_t ours_peak = 0, baseline_peak = 0;  ///< working bytes, max over repetitions
  std::int64_t rss_loaded = 0;                    ///< resident bytes with the mesh loaded
  std::int64_t label_differences = 0;
  double iou = 1.0;
  double baseline_first_flow = 0.0;
  bool has_flow = false;
  FlowComparison flow;
};

struct Summary {
  double min = 0.0, median = 0.0;
};
Summary summarise(std::vector<double> values);

/// `value` with `digits` digits after the point, for the tables.
std::string fixed(double value, int digits);

/// The stage names in report order: ours and the baseline's, the usual pipeline order first.
std::vector<std::string> stageNames(const std::vector<CaseRecord>& records);

nlohmann::json toJson(const std::vector<CaseRecord>& records, const nlohmann::json& machine);
std::string toMarkdown(const std::vector<CaseRecord>& records, const nlohmann::json& machine);

/// Time after load against faces, log-log, ours and the baseline for each box (minimum over
/// repetitions), drawn with vtkChartXY in an offscreen vtkContextView. Needs a display (run
/// under xvfb-run -a on a headless machine); returns false with a message otherwise.
bool writePlot(const nlohmann::json& report, const std::string& path, std::string& message);

}  // namespace grabcut3d::bench
