#include "grabcut3d/io/prompt_io.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"

namespace grabcut3d {

namespace {

using nlohmann::json;

class PromptParser {
 public:
  explicit PromptParser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(source_ + ": " + where + ": " + what);
  }

  const json& member(const json& object, const std::string& where, const char* key) const {
    if (!object.is_object()) fail(where, "expected an object");
    const auto found = object.find(key);
    if (found == object.end()) fail(where, std::string("missing field \"") + key + "\"");
    return *found;
  }

  double number(const json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "expected a number, got " + std::string(value.type_name()));
    return value.get<double>();
  }

  int integer(const json& value, const std::string& where) const {
    const double x = number(value, where);
    // Range first: converting an out-of-range double to int is undefined.
    if (!(x >= -1e9 && x <= 1e9) || x != std::floor(x)) {
      fail(where, "expected a whole number of at most 1e9");
    }
    return static_cast<int>(x);
  }

  std::vector<double> numbers(const json& value, const std::string& where,
                              std::size_t count) const {
    if (!value.is_array() || value.size() != count) {
      fail(where, "expected an array of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t k = 0; k < count; ++k) {
      out.push_back(number(value[k], where + "[" + std::to_string(k) + "]"));
    }
    return out;
  }

  PinholeCamera camera(const json& value, const std::string& where) const {
    PinholeCamera camera;
    camera.width = integer(member(value, where, "width"), where + ".width");
    camera.height = integer(member(value, where, "height"), where + ".height");
    camera.fx = number(member(value, where, "fx"), where + ".fx");
    camera.fy = number(member(value, where, "fy"), where + ".fy");
    camera.cx = number(member(value, where, "cx"), where + ".cx");
    camera.cy = number(member(value, where, "cy"), where + ".cy");
    const std::string matrix_where = where + ".world_to_camera";
    const json& matrix = member(value, where, "world_to_camera");
    if (!matrix.is_array() || matrix.size() != 4)
      fail(matrix_where, "expected 4 rows of 4 numbers");
    for (int r = 0; r < 4; ++r) {
      const auto row = numbers(matrix[r], matrix_where + "[" + std::to_string(r) + "]", 4);
      for (int c = 0; c < 4; ++c) camera.world_to_camera(r, c) = row[c];
    }
    return camera;
  }

  std::vector<Click> clicks(const json& document) const {
    std::vector<Click> out;
    if (!document.is_object()) return out;
    const auto found = document.find("clicks");
    if (found == document.end() || found->is_null()) return out;
    if (!found->is_array()) fail("clicks", "expected an array of clicks");
    for (std::size_t c = 0; c < found->size(); ++c) {
      const json& entry = (*found)[c];
      const std::string where = "clicks[" + std::to_string(c) + "]";
      Click click;
      click.camera = camera(member(entry, where, "camera"), where + ".camera");
      const auto pixel = numbers(member(entry, where, "pixel"), where + ".pixel", 2);
      click.pixel = {pixel[0], pixel[1]};
      const json& object = member(entry, where, "object");
      if (!object.is_boolean())
        fail(where + ".object", "expected true (object) or false (background), got " +
                                    std::string(object.type_name()));
      click.object = object.get<bool>();
      try {
        validateClick(click, c);
      } catch (const Error& error) {
        throw Error(source_ + ": " + error.what());
      }
      out.push_back(click);
    }
    return out;
  }

  std::vector<BoxPrompt> prompt(const json& document) const {
    const json& boxes = member(document, "top level", "boxes");
    if (!boxes.is_array()) fail("boxes", "expected an array of boxes");
    if (boxes.empty()) fail("boxes", "is empty; at least one box is needed");
    std::vector<BoxPrompt> out;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      const std::string where = "boxes[" + std::to_string(b) + "]";
      BoxPrompt box;
      box.camera = camera(member(boxes[b], where, "camera"), where + ".camera");
      const auto rect = numbers(member(boxes[b], where, "rect"), where + ".rect", 4);
      box.rect = {rect[0], rect[1], rect[2], rect[3]};
      const auto depth = boxes[b].find("depth");
      if (depth != boxes[b].end() && !depth->is_null()) {
        const auto range = numbers(*depth, where + ".depth", 2);
        box.depth = std::make_pair(range[0], range[1]);
      }
      try {
        validateBoxPrompt(box, b);
      } catch (const Error& error) {
        throw Error(source_ + ": " + error.what());
      }
      out.push_back(box);
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

PromptFile parsePromptWithClicks(const std::string& text, const std::string& source) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& error) {
    // parse_error, and out_of_range for numbers beyond double (found by fuzzing: "9e914").
    throw Error(source + ": malformed JSON (" + error.what() + ")");
  }
  const PromptParser parser(source);
  PromptFile prompt;
  prompt.boxes = parser.prompt(document);
  prompt.clicks = parser.clicks(document);
  return prompt;
}

std::vector<BoxPrompt> parsePrompt(const std::string& text, const std::string& source) {
  return parsePromptWithClicks(text, source).boxes;
}

PromptFile readPromptWithClicks(const std::string& path) {
  requireReadableFile(path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return parsePromptWithClicks(text.str(), path);
}

std::vector<BoxPrompt> readPrompt(const std::string& path) {
  return readPromptWithClicks(path).boxes;
}

namespace {

json cameraToJson(const PinholeCamera& camera) {
  json out = {{"width", camera.width}, {"height", camera.height}, {"fx", camera.fx},
              {"fy", camera.fy},       {"cx", camera.cx},         {"cy", camera.cy}};
  json matrix = json::array();
  for (int r = 0; r < 4; ++r) {
    matrix.push_back({camera.world_to_camera(r, 0), camera.world_to_camera(r, 1),
                      camera.world_to_camera(r, 2), camera.world_to_camera(r, 3)});
  }
  out["world_to_camera"] = matrix;
  return out;
}

}  // namespace

std::string promptToJson(const std::vector<BoxPrompt>& boxes, const std::vector<Click>& clicks) {
  json document;
  document["boxes"] = json::array();
  for (const BoxPrompt& box : boxes) {
    json entry = {{"camera", cameraToJson(box.camera)},
                  {"rect", {box.rect.u_min, box.rect.v_min, box.rect.u_max, box.rect.v_max}}};
    if (box.depth) entry["depth"] = {box.depth->first, box.depth->second};
    document["boxes"].push_back(entry);
  }
  if (!clicks.empty()) {
    document["clicks"] = json::array();
    for (const Click& click : clicks) {
      document["clicks"].push_back({{"camera", cameraToJson(click.camera)},
                                    {"pixel", {click.pixel.x(), click.pixel.y()}},
                                    {"object", click.object}});
    }
  }
  return document.dump(2) + "\n";
}

void writePrompt(const std::string& path, const std::vector<BoxPrompt>& boxes,
                 const std::vector<Click>& clicks) {
  writeTextFileAtomically(path, promptToJson(boxes, clicks));
}

}  // namespace grabcut3d
