// grabcut3d_eval: scores grabcut3d and its peers on a suite of scenes with ground truth
// (docs/evaluation.md defines the protocols and lists the commands behind every figure).

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <pcl/console/print.h>
#include <boost/program_options.hpp>

#include "click_protocol.h"
#include "command_line.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/binary_scores.h"
#include "grabcut3d/evaluation/label_transfer.h"
#include "grabcut3d/evaluation/prompt_protocol.h"
#include "grabcut3d/evaluation/segmentation_comparison.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/io/prompt_io.h"
#include "methods.h"
#include "parameter_options.h"
#include "report.h"
#include "suites.h"

namespace po = boost::program_options;
using namespace grabcut3d;
using namespace grabcut3d::eval;

namespace {

struct NamedMethod {
  std::string name;
  Method run;
};

// Parameters given on the command line: the peers' learned on the learn part (docs/evaluation.md),
// and another setting of ours to compare with the library defaults (grabcut3d_given).
struct Learned {
  Parameters ours;
  bool ours_given = false;
  MinCutOptions mincut;
  LccpOptions lccp;
};

// grabcut3d_colour's colour_weight: the best of the weights tried on the OSD learn frames
// (docs/evaluation.md, "Colour term"). Only OSD has colour: on the synthetic and PSB scenes
// the term would be inactive (grabcut3d_given with --colour-weight shows it).
constexpr double kColourWeight = 1.0;

// The comparison: every method on the protocol's box.
// With `ablation`, also ours with each of its ideas beyond the paper switched off in turn (the
// component filter itself is grabcut3d_paper, the refinement grabcut3d_one_iteration).
std::vector<NamedMethod> protocolMethods(const std::string& suite, const Learned& learned,
                                         bool ablation) {
  Parameters one_iteration;
  one_iteration.max_iterations = 1;
  // The paper's method: the whole frustum, one gamma for every box, no component filter, no
  // guard on the refinement.
  Parameters paper;
  paper.frustum.depth_reach = paper.frustum.hidden_reach = 0.0;
  paper.energy.gamma_reference_faces = 0.0;
  paper.component_filter.enabled = false;
  paper.guard.collapse_ratio = paper.guard.fallback_span = 0.0;
  std::vector<NamedMethod> methods = {{"box_only", boxOnly()},
                                      {"grabcut3d", grabcut3dMethod(Parameters())},
                                      {"grabcut3d_one_iteration", grabcut3dMethod(one_iteration)},
                                      {"grabcut3d_paper", grabcut3dMethod(paper)},
                                      {"pcl_mincut", pclMinCut(learned.mincut)},
                                      {"pcl_lccp", pclLccp(learned.lccp)}};
  if (learned.ours_given) methods.push_back({"grabcut3d_given", grabcut3dMethod(learned.ours)});
  if (ablation) {
    // Each idea beyond the paper switched off on its own.
    const std::pair<const char*, void (*)(Parameters&)> switched_off[] = {
        {"grabcut3d_without_visibility",
         [](Parameters& p) { p.component_filter.hidden_part_weight = 1.0; }},
        {"grabcut3d_without_hole_bridge",
         [](Parameters& p) { p.component_filter.hole_bridge_links = 0.0; }},
        {"grabcut3d_without_normal_filter", [](Parameters& p) { p.normal_filter.iterations = 0; }},
        {"grabcut3d_without_box_edge", [](Parameters& p) { p.box_edge.max_distance = 0.0; }},
        {"grabcut3d_without_filtered_sigma_u",
         [](Parameters& p) { p.energy.filtered_sigma_u_factor = 1.0; }},
        {"grabcut3d_without_occlusion_join",
         [](Parameters& p) { p.component_filter.occlusion_margin_links = 0.0; }},
        {"grabcut3d_without_guard",
         [](Parameters& p) { p.guard.collapse_ratio = p.guard.fallback_span = 0.0; }},
        {"grabcut3d_without_visible_span", [](Parameters& p) { p.guard.visible_span = false; }},
        {"grabcut3d_without_box_scaled_gamma",
         [](Parameters& p) { p.energy.gamma_reference_faces = 0.0; }},
        {"grabcut3d_without_hidden_reach", [](Parameters& p) { p.frustum.hidden_reach = 0.0; }}};
    for (const auto& [name, switch_off] : switched_off) {
      Parameters parameters;
      switch_off(parameters);
      methods.push_back({name, grabcut3dMethod(parameters)});
    }
  }
  if (suite == "osd") {  // the suite with colour
    Parameters colour;   // the colour term at the weight the OSD learn frames chose
    colour.colour.weight = kColourWeight;
    methods.push_back({"grabcut3d_colour", grabcut3dMethod(colour)});
    methods.push_back({"pcl_grabcut", pclGrabCut(GrabCutOptions())});
    GrabCutOptions textbook;
    textbook.textbook_beta = true;
    methods.push_back({"pcl_grabcut_textbook", pclGrabCut(textbook)});
  }
  return methods;
}

// --variant "NAME: FLAGS": ours with these parameter flags (the library's values for the rest),
// scored as variant_NAME: several settings compared in one run, each scene meshed once.
NamedMethod parseVariant(const std::string& spec) {
  const std::size_t colon = spec.find(':');
  const std::string name = colon == std::string::npos ? "" : spec.substr(0, colon);
  if (name.empty() || name.find_first_of(" ,\t") != std::string::npos)
    throw Error("--variant '" + spec + "': expected NAME: FLAGS (a name without spaces or commas)");
  Parameters parameters;
  po::options_description flags;
  apps::addParameterOptions(flags, parameters, apps::ParameterDefaults::kNone);
  po::variables_map values;
  try {
    po::store(po::command_line_parser(po::split_unix(spec.substr(colon + 1))).options(flags).run(),
              values);
    po::notify(values);
    validateParameters(parameters);
  } catch (const std::exception& e) {
    throw Error("--variant '" + name + "': " + e.what());
  }
  return {"variant_" + name, grabcut3dMethod(parameters)};
}

// The learn-part grids: ours (gamma, sigma_u, sigma_v) and the peers' parameters.
std::vector<NamedMethod> sweepMethods() {
  std::vector<NamedMethod> methods;
  for (double gamma : {50.0, 150.0, 450.0})
    for (double sigma_u : {0.5, 1.0, 2.0, 4.0})
      for (double sigma_v : {0.5, 1.0, 2.0, 4.0}) {
        Parameters p;
        p.energy.gamma = gamma, p.energy.sigma_u = sigma_u, p.energy.sigma_v = sigma_v;
        std::ostringstream name;
        name << "grabcut3d gamma=" << gamma << " sigma_u=" << sigma_u << " sigma_v=" << sigma_v;
        methods.push_back({name.str(), grabcut3dMethod(p)});
      }
  return methods;
}

std::vector<NamedMethod> tunePeerMethods() {
  std::vector<NamedMethod> methods;
  for (double radius : {0.5, 0.75, 1.0, 1.5})
    for (double sigma : {0.002, 0.005, 0.02}) {
      MinCutOptions o;
      o.radius_factor = radius, o.sigma = sigma;
      std::ostringstream name;
      name << "pcl_mincut radius_factor=" << radius << " sigma=" << sigma;
      methods.push_back({name.str(), pclMinCut(o)});
    }
  for (double margin : {0.1, 0.15, 0.3})
    for (double concavity : {5.0, 10.0, 20.0})
      for (double seed : {0.02, 0.03}) {
        LccpOptions o;
        o.margin = margin, o.concavity_tolerance = concavity, o.seed = seed;
        std::ostringstream name;
        name << "pcl_lccp margin=" << margin << " concavity=" << concavity << " seed=" << seed;
        methods.push_back({name.str(), pclLccp(o)});
      }
  return methods;
}

std::vector<std::uint8_t> scoringMask(const Scene& scene, const Prediction& prediction) {
  std::vector<std::uint8_t> mask;
  if (scene.score_points) {
    mask = prediction.points.empty() ? vertexMaskFromFaces(scene.mesh, prediction.faces)
                                     : prediction.points;
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && scene.valid_points[i];
  } else {
    mask = prediction.faces.empty() ? faceMaskFromVertices(scene.mesh, prediction.points)
                                    : prediction.faces;
  }
  return mask;
}

// FNV-1a of a label vector: the label digest's fingerprint of one prediction.
std::uint64_t labelHash(const std::vector<std::uint8_t>& labels) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::uint8_t label : labels) hash = (hash ^ label) * 1099511628211ull;
  return hash;
}

struct Evaluator {
  std::string suite;
  std::string images;   // folder for per-case overlays of organized frames ("" = none)
  std::string prompts;  // folder for each case's prompt files ("" = none)
  std::vector<CaseRow> rows;
  std::set<std::string> prompts_written;
  std::map<std::string, std::vector<double>> sweep;  // setting -> learn IoUs
  std::ostream* digest = nullptr;  // --label-digest: a line per prediction of ours or box_only

  void writeDigest(const std::string& what, const std::vector<std::uint8_t>& labels) {
    if (!digest) return;
    std::int64_t count = 0;
    for (std::uint8_t label : labels) count += label ? 1 : 0;
    *digest << what << " " << labels.size() << " " << count << " " << std::hex << labelHash(labels)
            << std::dec << "\n";
  }

  // Runs one method on one prompt of one case; returns the scoring mask (empty on error).
  std::vector<std::uint8_t> run(const Case& c, const NamedMethod& method, const std::string& prompt,
                                const std::vector<BoxPrompt>& boxes, bool record = true) {
    const Scene& scene = *c.scene;
    CaseRow row;
    row.scene = scene.name, row.split = scene.split, row.object = c.object;
    row.method = method.name, row.prompt = prompt;
    std::vector<std::uint8_t> mask;
    const auto start = std::chrono::steady_clock::now();
    try {
      mask = scoringMask(scene, method.run(scene, boxes));
    } catch (const std::exception& e) {
      row.error = e.what();
    }
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::vector<std::uint8_t> predicted =
        mask.empty() ? std::vector<std::uint8_t>(c.truth.size(), 0) : mask;
    const BinaryScores count = scoreBinary(predicted, c.truth);
    row.iou = count.iou(), row.precision = count.precision(), row.recall = count.recall();
    row.iou_area =
        scene.score_points ? NAN : scoreBinary(predicted, c.truth, scene.graph->areas).iou();
    if (record && (method.name.rfind("grabcut3d", 0) == 0 || method.name == "box_only"))
      writeDigest(scene.name + " " + c.object + " " + method.name + " " + prompt, mask);
    if (record && !prompts.empty()) {
      // Each prompt once: the methods of a case share it.
      const std::string path =
          prompts + "/" + scene.name + "_" + c.object + "_" + prompt + ".prompt.json";
      if (prompts_written.insert(path).second) writePrompt(path, boxes);
    }
    if (record && !images.empty() && scene.organized) {
      writeFrameOverlay(
          images + "/" + scene.name + "_" + c.object + "_" + method.name + "_" + prompt + ".png",
          *scene.organized, predicted, c.truth, boxes);
    }
    if (record) {
      std::cerr << "[" << suite << "] " << scene.name << " object " << c.object << " "
                << method.name << " (" << prompt << "): IoU " << std::fixed << std::setprecision(3)
                << row.iou << ", " << std::setprecision(2) << row.seconds << " s"
                << (row.error.empty() ? "" : " ERROR " + row.error) << "\n";
      rows.push_back(row);
    } else {
      sweep[method.name].push_back(row.iou);
    }
    return predicted;
  }
};

bool selected(const std::set<std::string>& only, const std::string& name) {
  return only.empty() || only.count(name);
}

void writeSweep(const std::string& folder,
                const std::map<std::string, std::vector<double>>& sweep) {
  std::ostringstream md, csv;
  md << "# Learn-part sweep\n\n| setting | cases | mean IoU | median IoU | worst IoU |\n"
        "| --- | ---: | ---: | ---: | ---: |\n";
  csv << "setting,cases,mean_iou,median_iou,worst_iou\n";
  for (auto [name, values] : sweep) {
    std::sort(values.begin(), values.end());
    double sum = 0;
    for (double v : values) sum += v;
    const std::size_t n = values.size();
    const double mean = sum / n,
                 median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    md << std::fixed << std::setprecision(3) << "| " << name << " | " << n << " | " << mean << " | "
       << median << " | " << values.front() << " |\n";
    csv << name << "," << n << "," << mean << "," << median << "," << values.front() << "\n";
  }
  writeTextFileAtomically(folder + "/sweep.md", md.str());
  writeTextFileAtomically(folder + "/sweep.csv", csv.str());
}

}  // namespace

int main(int argc, char** argv) try {
  std::string suite, data, out, method_list, images, prompts, label_digest;
  std::vector<std::string> variants;
  std::string jitter_list;
  bool jitter = false, do_sweep = false, tune_peers = false, ablation = false;
  int clicks = 0;
  Parameters click_parameters;
  Learned learned;
  po::options_description options(
      "usage: grabcut3d_eval --suite synthetic|osd|psb --data DIR --out OUTDIR [--methods LIST] "
      "[--jitter] [--sweep] [--tune-peers] [--clicks [N]]\n\n"
      "Writes OUTDIR/cases.csv, cases.json, summary.json, summary.md, iou_sorted.png (psb also\n"
      "models.csv, models.json; --sweep/--tune-peers sweep.csv, sweep.md; --clicks clicks.csv,\n"
      "clicks.json, clicks.md). Progress on stderr.\n"
      "docs/evaluation.md defines the protocols.\n\noptions");
  options.add_options()("help,h", "show this help")("suite", po::value(&suite),
                                                    "synthetic, osd or psb")(
      "data", po::value(&data),
      "folder laid out like ../shared/datasets/<suite> (synthetic: "
      "folders made by grabcut3d generate)")("out", po::value(&out), "output folder (created)")(
      "methods", po::value(&method_list), "comma-separated subset of the methods")(
      "jitter", po::bool_switch(&jitter), "also the fixed set of box jitters")(
      "jitter-methods", po::value(&jitter_list),
      "with --jitter: only these methods (comma-separated) get the jitters (default: ours, "
      "box_only, the ablation's and --variant's, LCCP and MinCut)")(
      "ablation", po::bool_switch(&ablation),
      "also ours with each idea beyond the paper off in turn (grabcut3d_without_visibility, "
      "grabcut3d_without_hole_bridge, grabcut3d_without_normal_filter, "
      "grabcut3d_without_box_edge, grabcut3d_without_filtered_sigma_u, "
      "grabcut3d_without_occlusion_join, grabcut3d_without_guard, "
      "grabcut3d_without_visible_span, grabcut3d_without_box_scaled_gamma, "
      "grabcut3d_without_hidden_reach; grabcut3d_paper is ours on the whole frustum with one "
      "gamma, without the component filter and the guard)")(
      "label-digest", po::value(&label_digest),
      "write a line per prediction of ours and box_only (case, method, prompt, size, count, "
      "hash of the labels) to this file: scripts/compare_labels.sh compares two builds with it")(
      "images", po::value(&images),
      "osd: write each case's frame with the prediction marked to this folder (created)")(
      "prompts", po::value(&prompts),
      "write each case's boxes to this folder (created) as SCENE_OBJECT_PROMPT.prompt.json, "
      "for grabcut3d segment --prompt (a jitter's PROMPT: jitterN)")(
      "variant", po::value(&variants)->composing(),
      "NAME: FLAGS, repeatable: also ours with these parameter flags, as variant_NAME, on every "
      "prompt ours gets (e.g. --variant 'one: --max-iterations 1')")(
      "sweep", po::bool_switch(&do_sweep), "also ours' (gamma, sigma_u, sigma_v) grid, learn part")(
      "tune-peers", po::bool_switch(&tune_peers), "also the peers' parameter grids, learn part")(
      "clicks", po::value(&clicks)->implicit_value(5),
      "synthetic, osd: also the corrective-click protocol, up to N clicks (default 5) after "
      "the box")(
      "mincut-radius",
      po::value(&learned.mincut.radius_factor)->default_value(learned.mincut.radius_factor),
      "pcl_mincut radius factor")(
      "mincut-sigma", po::value(&learned.mincut.sigma)->default_value(learned.mincut.sigma),
      "pcl_mincut sigma (scene units)")(
      "lccp-margin", po::value(&learned.lccp.margin)->default_value(learned.lccp.margin),
      "pcl_lccp margin")(
      "lccp-concavity",
      po::value(&learned.lccp.concavity_tolerance)->default_value(learned.lccp.concavity_tolerance),
      "pcl_lccp concavity tolerance (degrees)")(
      "lccp-seed", po::value(&learned.lccp.seed)->default_value(learned.lccp.seed),
      "pcl_lccp seed resolution (scene units)");
  // Any of these makes grabcut3d_given: ours with the given values, the library's for the rest.
  po::options_description ours_options(
      "grabcut3d_given (ours with these values, default the library's)");
  apps::addParameterOptions(ours_options, learned.ours, apps::ParameterDefaults::kNone,
                            apps::notInGroup("clicks"));
  options.add(ours_options);
  po::options_description click_options("with --clicks: the clicks' parameters");
  apps::addParameterOptions(click_options, click_parameters, apps::ParameterDefaults::kShown,
                            apps::inGroup("clicks"));
  options.add(click_options);
  const std::optional<po::variables_map> parsed = apps::parseArguments(options, argc, argv);
  if (!parsed) return 0;
  const po::variables_map& values = *parsed;
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);  // PCL's GrabCut logs every pass
  if (suite != "synthetic" && suite != "osd" && suite != "psb")
    throw Error("--suite must be synthetic, osd or psb (got '" + suite + "')");
  if (data.empty() || out.empty()) throw Error("--data and --out are required");
  for (const auto& option : ours_options.options())
    learned.ours_given = learned.ours_given || values.count(option->long_name()) > 0;
  validateParameters(learned.ours);
  validateParameters(click_parameters);
  if (values.count("clicks") && (clicks < 1 || clicks > 50))
    throw Error("--clicks must lie in [1, 50], got " + std::to_string(clicks));
  if (clicks > 0 && suite == "psb")
    throw Error("--clicks: the click protocol runs on the synthetic and osd suites only");
  const auto nameSet = [](const std::string& text) {
    std::set<std::string> names;
    std::stringstream list(text);
    std::string item;
    while (std::getline(list, item, ','))
      if (!item.empty()) names.insert(item);
    return names;
  };
  const std::set<std::string> only = nameSet(method_list), jittered = nameSet(jitter_list);
  std::filesystem::create_directories(out);
  if (!std::filesystem::is_directory(out)) throw Error(out + ": cannot create the folder");

  if (!images.empty()) std::filesystem::create_directories(images);
  if (!prompts.empty()) std::filesystem::create_directories(prompts);
  Evaluator evaluator{suite, images, prompts, {}, {}, {}};
  std::ofstream digest_file;
  if (!label_digest.empty()) {
    digest_file.open(label_digest);
    if (!digest_file) throw Error(label_digest + ": cannot open for writing");
    evaluator.digest = &digest_file;
  }
  std::vector<NamedMethod> methods;
  for (auto& m : protocolMethods(suite, learned, ablation))
    if (selected(only, m.name)) methods.push_back(m);
  for (const std::string& spec : variants) methods.push_back(parseVariant(spec));
  std::vector<NamedMethod> grid;
  if (do_sweep) grid = sweepMethods();
  if (tune_peers)
    for (auto& m : tunePeerMethods()) grid.push_back(m);
  const std::vector<Jitter> jitters = jitterSet();
  std::vector<ClickCaseRow> click_rows;

  auto runCases = [&](const std::vector<Case>& cases) {
    for (const Case& c : cases) {
      for (const NamedMethod& m : methods) {
        evaluator.run(c, m, "box", c.box);
        const bool ours_or_floor =
            m.name == "grabcut3d" || m.name == "grabcut3d_given" || m.name == "box_only";
        // A rule is chosen on every prompt it acts on, not only on the box.
        const bool every_prompt = ours_or_floor || m.name.rfind("variant_", 0) == 0;
        if (every_prompt && !c.two_views.empty()) evaluator.run(c, m, "two_views", c.two_views);
        if (every_prompt && !c.depth.empty()) evaluator.run(c, m, "depth", c.depth);
        if ((every_prompt || m.name == "pcl_lccp") && m.name != "box_only" && !c.tight.empty())
          evaluator.run(c, m, "tight", c.tight);
        // The ablation's variants get the jitters too: the visibility weight is about them.
        const bool ablation_variant =
            m.name.rfind("grabcut3d_without_", 0) == 0 || m.name.rfind("variant_", 0) == 0;
        const bool gets_jitters = jittered.empty()
                                      ? ours_or_floor || ablation_variant || m.name == "pcl_lccp" ||
                                            m.name == "pcl_mincut"
                                      : jittered.count(m.name) > 0;
        if (jitter && gets_jitters)
          for (std::size_t j = 0; j < jitters.size(); ++j)
            evaluator.run(
                c, m, "jitter" + std::to_string(j),
                {jitterBox(c.box.front(), jitters[j].du, jitters[j].dv, jitters[j].scale)});
      }
      if (clicks > 0) {
        const Scene& scene = *c.scene;
        click_rows.push_back(runClickProtocol(
            c, click_parameters, clicks, [&](const std::vector<std::uint8_t>& labels) {
              evaluator.writeDigest(scene.name + " " + c.object + " clicks", labels);
              return scoreBinary(scoringMask(scene, Prediction{labels, {}}), c.truth).iou();
            }));
        const ClickCaseRow& r = click_rows.back();
        std::cerr << "[" << suite << "] " << scene.name << " object " << c.object << " clicks: IoU"
                  << std::fixed << std::setprecision(3);
        for (double v : r.iou) std::cerr << " " << v;
        std::cerr << " [" << r.kinds << "]" << (r.error.empty() ? "" : " ERROR " + r.error) << "\n";
      }
      if (c.scene->split == "learn")
        for (const NamedMethod& m : grid) evaluator.run(c, m, "box", c.box, false);
      if (!grid.empty()) writeSweep(out, evaluator.sweep);
    }
  };

  std::vector<ModelRow> models;
  if (suite == "synthetic") {
    loadSyntheticSuite(data, [&](std::vector<Case>& cases) { runCases(cases); });
  } else if (suite == "osd") {
    loadOsdSuite(data, [&](std::vector<Case>& cases) { runCases(cases); });
  } else {
    loadPsbSuite(
        data, [&](std::vector<Case>& cases, const std::vector<std::vector<std::int32_t>>& humans) {
          const Scene& scene = *cases.front().scene;
          for (const NamedMethod& m : methods) {
            std::vector<std::vector<std::uint8_t>> claims;
            const std::size_t first_row = evaluator.rows.size();
            for (const Case& c : cases) claims.push_back(evaluator.run(c, m, "box", c.box));
            ModelRow row{scene.name, m.name, int(cases.size()), int(humans.size())};
            for (std::size_t r = first_row; r < evaluator.rows.size(); ++r)
              row.seconds += evaluator.rows[r].seconds;
            const std::vector<std::int32_t> assembled =
                assembleParts(claims, scene.graph->numNodes(), std::int32_t(claims.size()));
            const SegmentationComparison s =
                compareSegmentation(scene.mesh, scene.graph->areas, assembled, humans);
            row.pri = s.pri, row.npri = s.npri, row.rand_index = s.rand_index;
            row.cut_discrepancy = s.cut_discrepancy, row.hamming = s.hamming;
            row.hamming_rm = s.hamming_rm, row.hamming_rf = s.hamming_rf, row.gce = s.gce,
            row.lce = s.lce;
            std::cerr << "[psb] model " << scene.name << " " << m.name << ": 3D-PRI " << std::fixed
                      << std::setprecision(3) << s.pri << ", 3D-NPRI " << s.npri << "\n";
            models.push_back(row);
          }
        });
  }
  if (!click_rows.empty()) {
    writeClickTables(out, suite, click_rows, clicks);
    std::cerr << "grabcut3d_eval: click tables of " << click_rows.size() << " cases written to "
              << out << "/clicks.md\n";
  }
  if (evaluator.rows.empty()) {
    if (!grid.empty() || !click_rows.empty()) return 0;  // a sweep or the clicks alone
    throw Error(data + ": no case to evaluate");
  }
  writeCaseRows(out, evaluator.rows);
  if (!models.empty()) writeModelRows(out, models);
  writeSummary(out, suite, summarize(evaluator.rows, models));
  writeLosses(out, evaluator.rows);
  writeSortedIouPlot(out, evaluator.rows);
  std::cerr << "grabcut3d_eval: " << evaluator.rows.size() << " rows written to " << out << "\n";
  return 0;
} catch (const std::exception& error) {
  std::cerr << "grabcut3d_eval: " << error.what() << "\n";
  return 2;
}
