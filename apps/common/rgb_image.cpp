#include "rgb_image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"

namespace grabcut3d::apps {

static_assert(sizeof(Rgb) == 3, "RgbImage copies its pixels as 3 bytes each");

void writePNG(vtkImageData* image, const std::string& path) {
  writeFileAtomically(path, [&](const std::string& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(image);
    writer->Write();
    if (writer->GetErrorCode() != 0) throw Error(path + ": cannot write the PNG image");
  });
}

RgbImage::RgbImage(int width, int height, const Rgb& background)
    : width_(width), height_(height), pixels_(std::size_t(width) * height, background) {}

const Rgb& RgbImage::at(int x, int y) const {
  return pixels_[std::size_t(y) * width_ + x];
}

void RgbImage::fill(const Rgb& colour) {
  std::fill(pixels_.begin(), pixels_.end(), colour);
}

void RgbImage::set(int x, int y, const Rgb& colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  pixels_[std::size_t(y) * width_ + x] = colour;
}

void RgbImage::dot(int x, int y, const Rgb& colour, int r) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) set(x + dx, y + dy, colour);
}

void RgbImage::line(double x0, double y0, double x1, double y1, const Rgb& colour, int r) {
  const int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const double t = double(s) / steps;
    dot(int(std::lround(x0 + t * (x1 - x0))), int(std::lround(y0 + t * (y1 - y0))), colour, r);
  }
}

void RgbImage::writePNG(const std::string& path) const {
  vtkNew<vtkImageData> image;
  copyTo(image);
  apps::writePNG(image, path);
}

void RgbImage::copyTo(vtkImageData* image) const {
  image->SetDimensions(width_, height_, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), pixels_.data(), pixels_.size() * sizeof(Rgb));
  image->Modified();
}

RgbImage frameImage(const pcl::PointCloud<pcl::PointXYZRGBA>& frame, double brightness,
                    const std::optional<Rgb>& no_depth) {
  const int width = int(frame.width), height = int(frame.height);
  RgbImage image(width, height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const auto& p = frame[std::size_t(v) * width + u];
      const Rgb colour = no_depth && !std::isfinite(p.z)
                             ? *no_depth
                             : Rgb{static_cast<unsigned char>(p.r * brightness),
                                   static_cast<unsigned char>(p.g * brightness),
                                   static_cast<unsigned char>(p.b * brightness)};
      image.set(u, height - 1 - v, colour);
    }
  return image;
}

bool hasColour(const pcl::PointCloud<pcl::PointXYZRGBA>& frame) {
  return std::any_of(frame.begin(), frame.end(), [](const pcl::PointXYZRGBA& p) {
    return std::isfinite(p.z) && (p.r || p.g || p.b);
  });
}

RgbImage depthImage(const pcl::PointCloud<pcl::PointXYZRGBA>& frame, const Rgb& no_depth) {
  const int width = int(frame.width), height = int(frame.height);
  float near = std::numeric_limits<float>::infinity(), far = -near;
  for (const auto& p : frame)
    if (std::isfinite(p.z)) near = std::min(near, p.z), far = std::max(far, p.z);
  const float span = far > near ? far - near : 1.0f;
  RgbImage image(width, height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const auto& p = frame[std::size_t(v) * width + u];
      if (!std::isfinite(p.z)) {
        image.set(u, height - 1 - v, no_depth);
        continue;
      }
      const auto grey =
          static_cast<unsigned char>(std::lround(230.0f - 170.0f * (p.z - near) / span));
      image.set(u, height - 1 - v, Rgb{grey, grey, grey});
    }
  return image;
}

void markPixels(RgbImage& image, const std::vector<std::uint8_t>& mask, const Rgb& colour,
                int share, int of) {
  const int width = image.width(), height = image.height();
  if (mask.size() != std::size_t(width) * height)
    throw Error(std::to_string(mask.size()) + " labels for an image of " +
                std::to_string(std::size_t(width) * height) + " pixels");
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      if (!mask[std::size_t(v) * width + u]) continue;
      Rgb marked = image.at(u, height - 1 - v);
      for (int c = 0; c < 3; ++c)
        marked[c] = static_cast<unsigned char>((marked[c] * (of - share) + colour[c] * share) / of);
      image.set(u, height - 1 - v, marked);
    }
}

void outlineRect(RgbImage& image, double u0, double v0, double u1, double v1, const Rgb& colour,
                 int thickness) {
  // y up: the rows v0 and v1 are at these heights.
  const double top = image.height() - 1 - v0, bottom = image.height() - 1 - v1;
  for (int t = 0; t < thickness; ++t) {
    image.line(u0, top - t, u1, top - t, colour, 0);
    image.line(u1 - t, top, u1 - t, bottom, colour, 0);
    image.line(u1, bottom + t, u0, bottom + t, colour, 0);
    image.line(u0 + t, bottom, u0 + t, top, colour, 0);
  }
}

}  // namespace grabcut3d::apps
