#include "report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "grabcut3d/io/mesh_io.h"

namespace grabcut3d::eval {
namespace {

double mean(const std::vector<double>& v) {
  double sum = 0;
  int n = 0;
  for (double x : v)
    if (!std::isnan(x)) sum += x, ++n;
  return n ? sum / n : NAN;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

nlohmann::json number(double x) {
  return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
}

nlohmann::json iouStats(const std::vector<const CaseRow*>& rows) {
  std::vector<double> iou, precision, recall, area, seconds;
  int failures = 0;
  for (const CaseRow* r : rows) {
    iou.push_back(r->iou), precision.push_back(r->precision), recall.push_back(r->recall);
    area.push_back(r->iou_area), seconds.push_back(r->seconds);
    failures += !r->error.empty();
  }
  nlohmann::json j;
  j["cases"] = rows.size();
  j["mean_iou"] = number(mean(iou));
  j["median_iou"] = number(median(iou));
  j["worst_iou"] = iou.empty() ? nlohmann::json(nullptr)
                               : nlohmann::json(*std::min_element(iou.begin(), iou.end()));
  j["mean_precision"] = number(mean(precision));
  j["mean_recall"] = number(mean(recall));
  j["mean_iou_area"] = number(mean(area));
  j["mean_seconds"] = number(mean(seconds));
  j["failures"] = failures;
  return j;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string fixed(const nlohmann::json& x, int digits = 3) {
  if (!x.is_number()) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x.get<double>();
  return s.str();
}

// The default method, against which every other is compared case by case.
const std::string kOurs = "grabcut3d";
// An IoU difference below this is a tie (noise of a few faces or points).
constexpr double kClearIouMargin = 0.01;

std::string caseKey(const CaseRow& row) {
  return row.scene + "|" + row.object + "|" + row.prompt;
}

std::map<std::string, const CaseRow*> oursByCase(const std::vector<CaseRow>& rows) {
  std::map<std::string, const CaseRow*> ours;
  for (const CaseRow& r : rows)
    if (r.method == kOurs) ours[caseKey(r)] = &r;
  return ours;
}

// Counts the cases (same scene, object and prompt) where a method is clearly better or worse
// than ours: where ours loses, the tables say so.
void compareWithOurs(const std::vector<const CaseRow*>& group,
                     const std::map<std::string, const CaseRow*>& ours, nlohmann::json& stats) {
  if (group.empty() || group.front()->method == kOurs) return;
  int better = 0, worse = 0, paired = 0;
  for (const CaseRow* r : group) {
    const auto it = ours.find(caseKey(*r));
    if (it == ours.end()) continue;
    ++paired;
    better += r->iou > it->second->iou + kClearIouMargin;
    worse += r->iou < it->second->iou - kClearIouMargin;
  }
  if (!paired) return;
  stats["cases_better_than_grabcut3d"] = better;
  stats["cases_worse_than_grabcut3d"] = worse;
}

}  // namespace

std::string summaryKey(const CaseRow& row) {
  if (row.prompt == "box") return row.method;
  if (row.prompt.rfind("jitter", 0) == 0) return row.method + "_jitter";
  return row.method + "_" + row.prompt;
}

nlohmann::json summarize(const std::vector<CaseRow>& rows, const std::vector<ModelRow>& models) {
  std::map<std::string, std::vector<const CaseRow*>> groups;
  std::map<std::string, std::map<std::string, std::vector<const CaseRow*>>> by_split;
  std::map<std::string, double> protocol_iou;  // method|scene|object -> IoU with the box
  for (const CaseRow& r : rows) {
    groups[summaryKey(r)].push_back(&r);
    by_split[summaryKey(r)][r.split].push_back(&r);
    if (r.prompt == "box") protocol_iou[r.method + "|" + r.scene + "|" + r.object] = r.iou;
  }
  const std::map<std::string, const CaseRow*> ours = oursByCase(rows);
  nlohmann::json methods = nlohmann::json::object();
  for (const auto& [key, group] : groups) {
    nlohmann::json j = iouStats(group);
    compareWithOurs(group, ours, j);
    for (const auto& [split, part] : by_split[key]) {
      j[split] = iouStats(part);
      compareWithOurs(part, ours, j[split]);
    }
    if (key.size() > 7 && key.compare(key.size() - 7, 7, "_jitter") == 0) {
      std::vector<double> change;
      for (const CaseRow* r : group) {
        const auto it = protocol_iou.find(r->method + "|" + r->scene + "|" + r->object);
        if (it != protocol_iou.end()) change.push_back(std::abs(r->iou - it->second));
      }
      j["mean_abs_iou_change"] = number(mean(change));
      j["max_abs_iou_change"] =
          change.empty() ? nlohmann::json(nullptr)
                         : nlohmann::json(*std::max_element(change.begin(), change.end()));
    }
    methods[key] = j;
  }
  std::map<std::string, std::vector<const ModelRow*>> model_groups;
  for (const ModelRow& m : models) model_groups[m.method].push_back(&m);
  for (const auto& [method, group] : model_groups) {
    auto collect = [&group](double ModelRow::*field) {
      std::vector<double> v;
      for (const ModelRow* m : group) v.push_back(m->*field);
      return number(mean(v));
    };
    nlohmann::json& j = methods[method];
    j["models"] = group.size();
    j["mean_pri"] = collect(&ModelRow::pri);
    j["mean_npri"] = collect(&ModelRow::npri);
    j["mean_rand_index"] = collect(&ModelRow::rand_index);
    j["mean_cut_discrepancy"] = collect(&ModelRow::cut_discrepancy);
    j["mean_hamming"] = collect(&ModelRow::hamming);
    j["mean_hamming_rm"] = collect(&ModelRow::hamming_rm);
    j["mean_hamming_rf"] = collect(&ModelRow::hamming_rf);
    j["mean_gce"] = collect(&ModelRow::gce);
    j["mean_lce"] = collect(&ModelRow::lce);
    j["mean_model_seconds"] = collect(&ModelRow::seconds);
  }
  return nlohmann::json{{"methods", methods}};
}

void writeCaseRows(const std::string& folder, const std::vector<CaseRow>& rows) {
  std::ostringstream csv;
  csv << std::setprecision(6);
  csv << "scene,split,object,method,prompt,iou,precision,recall,iou_area,seconds,error\n";
  nlohmann::json json = nlohmann::json::array();
  for (const CaseRow& r : rows) {
    csv << csvField(r.scene) << "," << r.split << "," << csvField(r.object) << "," << r.method
        << "," << r.prompt << "," << r.iou << "," << r.precision << "," << r.recall << ","
        << (std::isnan(r.iou_area) ? std::string() : std::to_string(r.iou_area)) << "," << r.seconds
        << "," << csvField(r.error) << "\n";
    json.push_back({{"scene", r.scene},
                    {"split", r.split},
                    {"object", r.object},
                    {"method", r.method},
                    {"prompt", r.prompt},
                    {"iou", r.iou},
                    {"precision", r.precision},
                    {"recall", r.recall},
                    {"iou_area", number(r.iou_area)},
                    {"seconds", r.seconds},
                    {"error", r.error}});
  }
  writeTextFileAtomically(folder + "/cases.csv", csv.str());
  writeTextFileAtomically(folder + "/cases.json", json.dump(1) + "\n");
}

void writeModelRows(const std::string& folder, const std::vector<ModelRow>& rows) {
  std::ostringstream csv;
  csv << std::setprecision(6);
  csv << "scene,method,parts,humans,pri,npri,rand_index,cut_discrepancy,hamming,hamming_rm,"
         "hamming_rf,gce,lce,seconds\n";
  nlohmann::json json = nlohmann::json::array();
  for (const ModelRow& m : rows) {
    csv << m.scene << "," << m.method << "," << m.parts << "," << m.humans << "," << m.pri << ","
        << m.npri << "," << m.rand_index << "," << m.cut_discrepancy << "," << m.hamming << ","
        << m.hamming_rm << "," << m.hamming_rf << "," << m.gce << "," << m.lce << "," << m.seconds
        << "\n";
    json.push_back({{"scene", m.scene},
                    {"method", m.method},
                    {"parts", m.parts},
                    {"humans", m.humans},
                    {"pri", m.pri},
                    {"npri", m.npri},
                    {"rand_index", m.rand_index},
                    {"cut_discrepancy", number(m.cut_discrepancy)},
                    {"hamming", m.hamming},
                    {"hamming_rm", m.hamming_rm},
                    {"hamming_rf", m.hamming_rf},
                    {"gce", m.gce},
                    {"lce", m.lce},
                    {"seconds", m.seconds}});
  }
  writeTextFileAtomically(folder + "/models.csv", csv.str());
  writeTextFileAtomically(folder + "/models.json", json.dump(1) + "\n");
}

void writeSummary(const std::string& folder, const std::string& suite,
                  const nlohmann::json& summary) {
  writeTextFileAtomically(folder + "/summary.json", summary.dump(2) + "\n");
  std::ostringstream md;
  md << "# grabcut3d_eval --suite " << suite << "\n\n";
  std::set<std::string> splits;
  for (const auto& [key, j] : summary["methods"].items())
    for (const char* s : {"learn", "test"})
      if (j.contains(s)) splits.insert(s);
  auto table = [&md](const nlohmann::json& methods, const std::string& split) {
    md << "| method | cases | mean IoU | median IoU | worst IoU | precision | recall | "
          "area IoU | s/case | failures | better / worse than grabcut3d |\n| --- | ---: | ---: "
          "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& [key, all] : methods.items()) {
      const nlohmann::json& j = split.empty() ? all : all.value(split, nlohmann::json());
      if (!j.is_object() || !j.contains("cases") || j["cases"].get<int>() == 0) continue;
      md << "| " << key << " | " << j["cases"] << " | " << fixed(j["mean_iou"]) << " | "
         << fixed(j["median_iou"]) << " | " << fixed(j["worst_iou"]) << " | "
         << fixed(j["mean_precision"]) << " | " << fixed(j["mean_recall"]) << " | "
         << fixed(j["mean_iou_area"]) << " | " << fixed(j["mean_seconds"], 2) << " | "
         << j["failures"] << " | ";
      if (j.contains("cases_better_than_grabcut3d")) {
        md << j["cases_better_than_grabcut3d"] << " / " << j["cases_worse_than_grabcut3d"];
      } else {
        md << "–";
      }
      md << " |\n";
    }
    md << "\n";
  };
  for (const std::string& split : splits) {
    md << "## " << split << " part\n\n";
    table(summary["methods"], split);
  }
  md << "## all cases\n\n";
  table(summary["methods"], "");
  bool has_models = false;
  for (const auto& [key, j] : summary["methods"].items()) has_models |= j.contains("models");
  if (has_models) {
    md << "## assembled segmentations against all human segmentations\n\n"
          "| method | models | 3D-PRI | 3D-NPRI | RI | CD | HD | Rm | Rf | GCE | LCE | s/model |\n"
          "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const auto& [key, j] : summary["methods"].items()) {
      if (!j.contains("models")) continue;
      md << "| " << key << " | " << j["models"] << " | " << fixed(j["mean_pri"]) << " | "
         << fixed(j["mean_npri"]) << " | " << fixed(j["mean_rand_index"]) << " | "
         << fixed(j["mean_cut_discrepancy"]) << " | " << fixed(j["mean_hamming"]) << " | "
         << fixed(j["mean_hamming_rm"]) << " | " << fixed(j["mean_hamming_rf"]) << " | "
         << fixed(j["mean_gce"]) << " | " << fixed(j["mean_lce"]) << " | "
         << fixed(j["mean_model_seconds"], 2) << " |\n";
    }
    md << "\n";
  }
  for (const auto& [key, j] : summary["methods"].items())
    if (j.contains("mean_abs_iou_change")) {
      md << "Jitter (" << key << "): mean |IoU change| " << fixed(j["mean_abs_iou_change"])
         << ", max " << fixed(j["max_abs_iou_change"]) << "\n\n";
    }
  writeTextFileAtomically(folder + "/summary.md", md.str());
}

void writeLosses(const std::string& folder, const std::vector<CaseRow>& rows) {
  const std::map<std::string, const CaseRow*> ours = oursByCase(rows);
  struct Loss {
    const CaseRow* ours;
    const CaseRow* peer;
  };
  std::map<std::string, Loss> best;  // case -> the peer clearly ahead of ours by most
  for (const CaseRow& r : rows) {
    if (r.method.rfind(kOurs, 0) == 0 || r.method == "box_only") continue;
    const auto it = ours.find(caseKey(r));
    if (it == ours.end() || r.iou <= it->second->iou + kClearIouMargin) continue;
    auto [slot, fresh] = best.try_emplace(caseKey(r), Loss{it->second, &r});
    if (!fresh && r.iou > slot->second.peer->iou) slot->second.peer = &r;
  }
  std::vector<Loss> losses;
  for (const auto& [key, loss] : best) losses.push_back(loss);
  std::stable_sort(losses.begin(), losses.end(), [](const Loss& a, const Loss& b) {
    return a.peer->iou - a.ours->iou > b.peer->iou - b.ours->iou;
  });
  std::ostringstream md;
  md << "# Cases where a peer is clearly ahead of grabcut3d\n\n"
     << "A peer is ahead when its IoU exceeds ours (library defaults) by more than "
     << kClearIouMargin << " on the same scene, object and prompt; the best such peer per case, "
     << "largest gap first. " << losses.size() << " cases.\n\n"
     << "| scene | split | object | prompt | grabcut3d IoU | peer | peer IoU | gap |\n"
     << "| --- | --- | ---: | --- | ---: | --- | ---: | ---: |\n";
  for (const Loss& l : losses) {
    md << "| " << l.ours->scene << " | " << l.ours->split << " | " << l.ours->object << " | "
       << l.ours->prompt << " | " << fixed(l.ours->iou) << " | " << l.peer->method << " | "
       << fixed(l.peer->iou) << " | " << fixed(l.peer->iou - l.ours->iou) << " |\n";
  }
  writeTextFileAtomically(folder + "/losses.md", md.str());
}

}  // namespace grabcut3d::eval
