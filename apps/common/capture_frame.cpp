#include "capture_frame.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include <pcl/common/io.h>
#include <pcl/conversions.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/cloud/cloud_io.h"
#include "grabcut3d/cloud/frame_camera.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/viewer/scene_view.h"

namespace grabcut3d::apps {

PixelRect parseRect(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
      throw Error(flag + " " + text + ": '" + item + "' is not a number; expected u0,v0,u1,v1");
    values.push_back(value);
  }
  if (values.size() != 4)
    throw Error(flag + " " + text + ": expected four numbers u0,v0,u1,v1 (pixels), got " +
                std::to_string(values.size()));
  return {values[0], values[1], values[2], values[3]};
}

std::string rectText(const PixelRect& r) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << "[" << r.u_min << ", " << r.v_min << ", " << r.u_max
      << ", " << r.v_max << "]";
  return out.str();
}

BoxPrompt frameBox(const std::string& name, const PinholeCamera& camera, const PixelRect& rect) {
  try {
    return clippedPixelBox(camera, rect);
  } catch (const Error& error) {
    std::string message = error.what();
    if (message.rfind("box 0: ", 0) == 0) message = message.substr(7);
    throw Error(name + ": the box " + rectText(rect) + " does not fit the frame: " + message);
  }
}

std::optional<std::string> openNI2Source(const std::string& input) {
  if (input.rfind("openni2:", 0) == 0) return input.substr(8);
  std::string extension = std::filesystem::path(input).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".oni") return input;
  return std::nullopt;
}

pcl::PolygonMesh objectMesh(const CaptureFrame& frame, const std::vector<std::int32_t>& triangles) {
  std::unordered_map<std::int32_t, std::uint32_t> index_of;
  CaptureFrame vertices;
  vertices.header = frame.header;
  pcl::PolygonMesh object;
  object.header = frame.header;
  object.polygons.resize(triangles.size() / 3);
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const auto [at, added] = index_of.try_emplace(triangles[k], std::uint32_t(vertices.size()));
    if (added) vertices.push_back(frame[triangles[k]]);
    object.polygons[k / 3].vertices.push_back(at->second);
  }
  vertices.width = std::uint32_t(vertices.size());
  vertices.height = 1;
  pcl::toPCLPointCloud2(vertices, object.cloud);
  return object;
}

RgbImage frameOverlay(const CaptureFrame& frame, const std::vector<std::uint8_t>& object,
                      const std::optional<PixelRect>& box) {
  const int width = int(frame.width), height = int(frame.height);
  if (!object.empty() && object.size() != frame.size())
    throw Error(std::to_string(object.size()) + " labels for a frame of " +
                std::to_string(frame.size()) + " pixels");
  // A depth-only camera's frames are black: shade them by depth instead.
  const Rgb no_depth{30, 30, 30};
  RgbImage image =
      hasColour(frame) ? frameImage(frame, 1.0, no_depth) : depthImage(frame, no_depth);
  if (!object.empty()) markPixels(image, object, kObjectColour, 2, 3);
  if (!box) return image;
  // The box, two pixels wide, clipped to the image.
  const int u0 = std::clamp(int(std::lround(box->u_min)), 0, width - 1);
  const int u1 = std::clamp(int(std::lround(box->u_max)), 0, width - 1);
  const int v0 = std::clamp(int(std::lround(box->v_min)), 0, height - 1);
  const int v1 = std::clamp(int(std::lround(box->v_max)), 0, height - 1);
  outlineRect(image, u0, v0, u1, v1, kBoxColours[0], 2);
  return image;
}

void writeFrameImage(const std::string& path, const CaptureFrame& frame,
                     const std::vector<std::uint8_t>& object, const PixelRect& box) {
  if (object.size() != frame.size())
    throw Error(path + ": " + std::to_string(object.size()) + " labels for a frame of " +
                std::to_string(frame.size()) + " pixels");
  frameOverlay(frame, object, box).writePNG(path);
}

void writeFrameOutputs(const std::string& folder, std::size_t index, const CaptureFrame& frame,
                       const FollowStep& step) {
  const std::vector<std::uint8_t>& object = step.cut.mask;
  pcl::Indices object_indices;
  for (std::size_t i = 0; i < object.size(); ++i)
    if (object[i]) object_indices.push_back(pcl::index_t(i));
  const std::string stem = folder + "/frame_" + std::to_string(index);
  saveMeshPLY(stem + ".object.ply", objectMesh(frame, step.cut.object_triangles));
  CaptureFrame object_cloud;
  pcl::copyPointCloud(frame, object_indices, object_cloud);
  savePCD(stem + ".object.pcd", object_cloud);
  writeLabels(stem + ".labels.txt", object);
  writeFrameImage(stem + ".png", frame, object, step.box.rect);
}

nlohmann::json frameReport(std::size_t index, const std::string& name, const CaptureFrame& frame,
                           const FollowStep& step, double seconds, double read_seconds,
                           double write_seconds) {
  const OrganizedFrameResult& result = step.cut;
  const SegmentationResult& segmentation = result.segmentation;
  const PixelRect& rect = step.box.rect;
  std::int64_t valid_points = 0, object_points = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) valid_points += std::isfinite(frame[i].z);
  for (std::uint8_t label : result.mask) object_points += label != 0;
  auto stage = [&](const char* stage) {
    double total = 0.0;
    for (const auto& [stage_name, stage_seconds] : result.timings)
      if (stage_name == stage) total += stage_seconds;
    return total;
  };
  nlohmann::json timings = {{"read", read_seconds},    {"mesh", stage("mesh") + stage("region")},
                            {"graph", stage("graph")}, {"cut", stage("cut")},
                            {"mask", stage("mask")},   {"write", write_seconds}};
  return {
      {"frame", index},
      {"file", name},
      {"width", frame.width},
      {"height", frame.height},
      {"rect", {rect.u_min, rect.v_min, rect.u_max, rect.v_max}},
      {"points", valid_points},
      {"window",
       {result.window.u_begin, result.window.v_begin, result.window.u_end, result.window.v_end}},
      {"whole_frame", result.whole_frame},
      {"window_faces", result.window_faces},
      {"region_faces", result.region_faces},
      {"object_seeds", result.object_seeds},
      {"faces_in_box", segmentation.initial_foreground},
      {"object_faces", segmentation.object_nodes},
      {"object_points", object_points},
      {"iterations", segmentation.iterations},
      {"fallback", segmentation.fallback},
      {"lost", object_points == 0},
      {"hidden", step.hidden},
      {"hidden_reason", step.reason},
      {"seconds", seconds},
      {"timings", timings}};
}

nlohmann::json captureReport(const std::string& input, const PixelRect& rect, bool follow) {
  return {{"input", input},
          {"rect", {rect.u_min, rect.v_min, rect.u_max, rect.v_max}},
          {"follow", follow},
          {"frames", nlohmann::json::array()}};
}

}  // namespace grabcut3d::apps
