#pragma once

// What grabcut3d_eval writes: per-case rows, per-model rows (PSB), the summaries and plots.

#include <map>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <nlohmann/json.hpp>

#include "grabcut3d/algorithm/box_prompt.h"

namespace grabcut3d::eval {

/// One extraction, scored.
struct CaseRow {
  std::string scene, split, object, method, prompt;
  double iou = 0, precision = 0, recall = 0;
  double iou_area = 0;  ///< NaN where elements are points (OSD)
  double seconds = 0;
  std::string error;  ///< non-empty when the method threw (scored as an empty mask)
};

/// One PSB model's assembled segmentation, scored against every human segmentation.
struct ModelRow {
  std::string scene, method;
  int parts = 0, humans = 0;
  double pri = 0, npri = 0, rand_index = 0, cut_discrepancy = 0, hamming = 0, hamming_rm = 0,
         hamming_rf = 0, gce = 0, lce = 0, seconds = 0;
};

/// The summary key of a row: the method, with "_" + prompt unless the prompt is the protocol's
/// box ("box"); the jitters are one group, "jitter".
std::string summaryKey(const CaseRow& row);

/// {"methods": {key: {"cases", "mean_iou", "median_iou", "worst_iou", ...}}}; for jitter keys
/// also "mean_abs_iou_change" against the same method's protocol box on the same case.
nlohmann::json summarize(const std::vector<CaseRow>& rows, const std::vector<ModelRow>& models);

void writeCaseRows(const std::string& folder, const std::vector<CaseRow>& rows);
void writeModelRows(const std::string& folder, const std::vector<ModelRow>& rows);
/// summary.json and summary.md (a table per split and for all cases).
void writeSummary(const std::string& folder, const std::string& suite,
                  const nlohmann::json& summary);

/// losses.md: every case (scene, object, prompt) where a peer's IoU beats ours (the library
/// defaults) by more than 0.01, with the best such peer, largest gap first.
void writeLosses(const std::string& folder, const std::vector<CaseRow>& rows);

/// iou_sorted.png: each summary key's per-case IoU in increasing order (as SHREC'12's figure 7
/// plots NPRI), one coloured curve per key, y from 0 to 1 with grid lines every 0.1. The PNG
/// has no text: iou_sorted.legend.txt names the colour of each key.
void writeSortedIouPlot(const std::string& folder, const std::vector<CaseRow>& rows);

/// An organized frame's colour image (dimmed) with a prediction marked per pixel: green = object
/// found, red = wrongly taken, blue = missed; the boxes of the sensor's own camera in yellow.
/// predicted and truth hold one entry per pixel (row-major).
void writeFrameOverlay(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& frame,
                       const std::vector<std::uint8_t>& predicted,
                       const std::vector<std::uint8_t>& truth, const std::vector<BoxPrompt>& boxes);

}  // namespace grabcut3d::eval
