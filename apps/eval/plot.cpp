#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "report.h"

namespace grabcut3d::eval {
namespace {

using Colour = std::array<unsigned char, 3>;

// A canvas drawn pixel by pixel: the plot needs no OpenGL context (headless machines).
class Canvas {
 public:
  Canvas(int width, int height) : width_(width), height_(height) {
    image_->SetDimensions(width, height, 1);
    image_->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    fill({255, 255, 255});
  }
  void fill(const Colour& c) {
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) set(x, y, c);
  }
  // (x, y) with y up, as VTK's image origin is the lower left corner.
  void set(int x, int y, const Colour& c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    auto* p = static_cast<unsigned char*>(image_->GetScalarPointer(x, y, 0));
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  void dot(int x, int y, const Colour& c, int r) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) set(x + dx, y + dy, c);
  }
  void line(double x0, double y0, double x1, double y1, const Colour& c, int r = 1) {
    const int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int s = 0; s <= steps; ++s) {
      const double t = double(s) / steps;
      dot(int(std::lround(x0 + t * (x1 - x0))), int(std::lround(y0 + t * (y1 - y0))), c, r);
    }
  }
  void save(const std::string& path) {
    writeFileAtomically(path, [this, &path](const std::string& temporary) {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(temporary.c_str());
      writer->SetInputData(image_);
      writer->Write();
      if (writer->GetErrorCode() != 0) throw Error(path + ": the PNG could not be written");
    });
  }

 private:
  int width_, height_;
  vtkNew<vtkImageData> image_;
};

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
  Canvas canvas(width, height);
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
  canvas.save(folder + "/iou_sorted.png");
  writeTextFileAtomically(folder + "/iou_sorted.legend.txt", legend.str());
}

void writeFrameOverlay(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& frame,
                       const std::vector<std::uint8_t>& predicted,
                       const std::vector<std::uint8_t>& truth,
                       const std::vector<BoxPrompt>& boxes) {
  const int width = int(frame.width), height = int(frame.height);
  Canvas canvas(width, height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::size_t i = std::size_t(v) * width + u;
      const auto& p = frame[i];
      // The frame's colour, dimmed so the marks stand out; y flipped (VTK's origin is lower left).
      Colour c = {static_cast<unsigned char>(p.r / 2), static_cast<unsigned char>(p.g / 2),
                  static_cast<unsigned char>(p.b / 2)};
      if (predicted[i] && truth[i]) c = {40, 200, 40};
      if (predicted[i] && !truth[i]) c = {230, 40, 40};
      if (!predicted[i] && truth[i]) c = {60, 90, 255};
      canvas.set(u, height - 1 - v, c);
    }
  const Colour yellow = {255, 230, 0};
  for (const BoxPrompt& box : boxes) {
    if (!box.camera.world_to_camera.isIdentity()) continue;  // another view's box
    const double u0 = box.rect.u_min, v0 = height - 1 - box.rect.v_min, u1 = box.rect.u_max,
                 v1 = height - 1 - box.rect.v_max;
    canvas.line(u0, v0, u1, v0, yellow, 0), canvas.line(u1, v0, u1, v1, yellow, 0);
    canvas.line(u1, v1, u0, v1, yellow, 0), canvas.line(u0, v1, u0, v0, yellow, 0);
  }
  canvas.save(path);
}

}  // namespace grabcut3d::eval
