#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "grabcut3d/io/mesh_io.h"
#include "report.h"
#include "rgb_image.h"

namespace grabcut3d::eval {
namespace {

using apps::RgbImage;
using Colour = apps::Rgb;

const std::vector<Colour> kPalette = {{31, 119, 180},  {255, 127, 14},  {44, 160, 44},
                                      {214, 39, 40},   {148, 103, 189}, {140, 86, 75},
                                      {227, 119, 194}, {127, 127, 127}, {188, 189, 34},
                                      {23, 190, 207},  {0, 0, 0},       {120, 200, 255}};

}  // namespace

void writeSortedIouPlot(const std::string& folder, const std::vector<CaseRow>& rows) {
  std::map<std::string, std::vector<double>> curves;
  for (const CaseRow& r : rows)
    if (r.prompt.rfind("jitter", 0) != 0) curves[summaryKey(r)].push_back(r.iou);
  const int width = 640, height = 400, left = 40, right = 20, bottom = 30, top = 20;
  RgbImage canvas(width, height);
  const Colour grid = {225, 225, 225}, axis = {90, 90, 90};
  auto px = [&](double t) { return left + t * (width - left - right); };
  auto py = [&](double iou) { return bottom + iou * (height - bottom - top); };
  for (int k = 0; k <= 10; ++k) canvas.line(px(0), py(k / 10.0), px(1), py(k / 10.0), grid, 0);
  canvas.line(px(0), py(0), px(1), py(0), axis, 0);
  canvas.line(px(0), py(0), px(0), py(1), axis, 0);
  std::ostringstream legend;
  legend << "iou_sorted.png: per-case IoU sorted increasingly (x: rank / (cases - 1), y: IoU "
            "0..1, grid every 0.1)\n";
  std::size_t index = 0;
  for (auto& [key, values] : curves) {
    const Colour& c = kPalette[index % kPalette.size()];
    std::sort(values.begin(), values.end());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double t = values.size() > 1 ? double(i) / (values.size() - 1) : 0.5;
      canvas.dot(int(px(t)), int(py(values[i])), c, 2);
      if (i > 0) {
        const double t0 = double(i - 1) / (values.size() - 1);
        canvas.line(px(t0), py(values[i - 1]), px(t), py(values[i]), c, 0);
      }
    }
    legend << key << ": rgb(" << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2]) << ")\n";
    ++index;
  }
  canvas.writePNG(folder + "/iou_sorted.png");
  writeTextFileAtomically(folder + "/iou_sorted.legend.txt", legend.str());
}

void writeFrameOverlay(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& frame,
                       const std::vector<std::uint8_t>& predicted,
                       const std::vector<std::uint8_t>& truth,
                       const std::vector<BoxPrompt>& boxes) {
  // The frame's colour, dimmed so the marks stand out.
  RgbImage image = apps::frameImage(frame, 0.5);
  const std::size_t pixels = frame.size();
  std::vector<std::uint8_t> found(pixels), taken(pixels), missed(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    found[i] = predicted[i] && truth[i];
    taken[i] = predicted[i] && !truth[i];
    missed[i] = !predicted[i] && truth[i];
  }
  apps::markPixels(image, found, {40, 200, 40});
  apps::markPixels(image, taken, {230, 40, 40});
  apps::markPixels(image, missed, {60, 90, 255});
  for (const BoxPrompt& box : boxes) {
    if (!box.camera.world_to_camera.isIdentity()) continue;  // another view's box
    apps::outlineRect(image, box.rect.u_min, box.rect.v_min, box.rect.u_max, box.rect.v_max,
                      {255, 230, 0});
  }
  image.writePNG(path);
}

}  // namespace grabcut3d::eval
