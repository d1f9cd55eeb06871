#include "click_protocol.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/evaluation/click_simulation.h"
#include "grabcut3d/evaluation/label_transfer.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/mesh/mesh_view.h"

namespace grabcut3d::eval {

namespace {

constexpr double kTarget = 0.9;

// Clicks to reach the target IoU; -1 when never within the row.
int clicksToTarget(const ClickCaseRow& row) {
  for (std::size_t k = 0; k < row.iou.size(); ++k)
    if (row.iou[k] >= kTarget) return static_cast<int>(k);
  return -1;
}

}  // namespace

ClickCaseRow runClickProtocol(const Case& c, const Parameters& parameters, int max_clicks,
                              const FaceScorer& score) {
  const Scene& scene = *c.scene;
  ClickCaseRow row{scene.name, scene.split, c.object, {}, 0, 0, {}, 0.0, {}};
  const auto start = std::chrono::steady_clock::now();
  try {
    const SurfaceGraph& graph = *scene.graph;
    const MeshView view = viewOfMeshArrays(scene.mesh);
    const std::vector<std::uint8_t> truth =
        scene.score_points ? faceMaskFromVertices(scene.mesh, c.truth) : c.truth;
    const GrabCutSolver solver(scene.graph, parameters);
    const std::vector<std::uint8_t> inside = insideAllFrusta(graph.positions, c.box);
    std::vector<ClickSeed> seeds;
    std::vector<std::uint8_t> labels =
        solver.segment(Prompt::ofForeground(inside, c.box, seeds)).labels;
    row.iou.push_back(score(labels));
    for (int k = 0; k < max_clicks; ++k) {
      const SimulatedClick next = largestErrorCentre(graph, labels, truth);
      if (next.node >= 0) {
        const auto click = clickOnNode(view, graph, c.box.front().camera, next.node, next.object);
        // clickOnNode made sure the pixel's ray hits this very face first.
        row.direct_clicks += click ? 0 : 1;
        row.kinds += next.object ? (click ? "+" : "P") : (click ? "-" : "M");
        seeds.push_back({next.node, next.object});
        ++row.clicks;
        labels = solver.segment(Prompt::ofForeground(inside, c.box, seeds)).labels;
      }
      row.iou.push_back(score(labels));
    }
  } catch (const std::exception& e) {
    row.error = e.what();
    row.iou.resize(static_cast<std::size_t>(max_clicks) + 1, 0.0);
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

void writeClickTables(const std::string& folder, const std::string& suite,
                      const std::vector<ClickCaseRow>& rows, int max_clicks) {
  std::ostringstream csv, md;
  csv << "scene,split,object,clicks_made,direct_clicks,kinds,noc90,seconds";
  for (int k = 0; k <= max_clicks; ++k) csv << ",iou_" << k;
  csv << ",error\n";
  nlohmann::json cases = nlohmann::json::array();
  for (const ClickCaseRow& r : rows) {
    csv << r.scene << "," << r.split << "," << r.object << "," << r.clicks << "," << r.direct_clicks
        << "," << r.kinds << "," << clicksToTarget(r) << "," << std::setprecision(4) << r.seconds;
    for (double v : r.iou) csv << "," << std::fixed << std::setprecision(4) << v;
    csv.unsetf(std::ios::fixed);
    std::string error = r.error;  // quoted, as CSV wants it
    for (std::size_t at = error.find('"'); at != std::string::npos; at = error.find('"', at + 2))
      error.insert(at, 1, '"');
    csv << "," << (error.empty() ? "" : "\"" + error + "\"") << "\n";
    cases.push_back({{"scene", r.scene},
                     {"split", r.split},
                     {"object", r.object},
                     {"iou", r.iou},
                     {"clicks_made", r.clicks},
                     {"direct_clicks", r.direct_clicks},
                     {"kinds", r.kinds},
                     {"noc90", clicksToTarget(r)},
                     {"seconds", r.seconds},
                     {"error", r.error}});
  }
  md << "# Corrective clicks: " << suite << "\n\n"
     << "Simulated user: after the box, up to " << max_clicks
     << " clicks, each at the centre of the largest wrongly labelled region (docs/evaluation.md)."
     << "\nNoC@90: clicks needed to reach IoU 0.9 (0: the box alone); a case that does not reach "
        "it within "
     << max_clicks << " clicks counts " << max_clicks << ".\n\n| split | cases |";
  for (int k = 0; k <= max_clicks; ++k) md << " IoU@" << k << " |";
  md << " NoC@90 | not at 0.9 after " << max_clicks
     << " | clicks made | direct clicks |\n| --- | ---: |";
  for (int k = 0; k <= max_clicks; ++k) md << " ---: |";
  md << " ---: | ---: | ---: | ---: |\n";
  nlohmann::json summary;
  for (const std::string split : {"learn", "test", "all"}) {
    std::vector<double> sum(static_cast<std::size_t>(max_clicks) + 1, 0.0);
    int n = 0, failures = 0, made = 0, direct = 0, errors = 0;
    double noc = 0;
    for (const ClickCaseRow& r : rows) {
      if (split != "all" && r.split != split) continue;
      ++n;
      for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += r.iou[k];
      const int needed = clicksToTarget(r);
      noc += needed < 0 ? max_clicks : needed;
      failures += needed < 0;
      made += r.clicks, direct += r.direct_clicks, errors += !r.error.empty();
    }
    if (n == 0) continue;
    std::vector<double> mean_iou;
    md << "| " << split << " | " << n << " |" << std::fixed << std::setprecision(3);
    for (double s : sum) {
      mean_iou.push_back(s / n);
      md << " " << s / n << " |";
    }
    md << " " << std::setprecision(2) << noc / n << " | " << failures << " | " << made << " | "
       << direct << " |\n";
    summary[split] = {{"cases", n},          {"mean_iou_after_clicks", mean_iou},
                      {"noc90", noc / n},    {"not_reached", failures},
                      {"clicks_made", made}, {"direct_clicks", direct},
                      {"errors", errors}};
  }
  writeTextFileAtomically(folder + "/clicks.csv", csv.str());
  writeTextFileAtomically(
      folder + "/clicks.json",
      nlohmann::json(
          {{"suite", suite}, {"max_clicks", max_clicks}, {"summary", summary}, {"cases", cases}})
              .dump(1) +
          "\n");
  writeTextFileAtomically(folder + "/clicks.md", md.str());
}

}  // namespace grabcut3d::eval
