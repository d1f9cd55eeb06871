#pragma once

// Pictures the tools draw pixel by pixel, with no OpenGL context (headless machines): the
// overlays of organized frames (grabcut3d capture, grabcut3d_eval --images) and the eval's plot;
// and the one PNG writer of the tools.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

class vtkImageData;

namespace grabcut3d::apps {

using Rgb = std::array<unsigned char, 3>;

/// Writes `image` as a PNG, atomically (writeFileAtomically). Throws Error naming the path when
/// it cannot be written.
void writePNG(vtkImageData* image, const std::string& path);

/// A width x height RGB image. (x, y) count from the lower left corner, y up, as VTK's images
/// do; the frame functions below take a frame's pixels (u right, v down) instead.
class RgbImage {
 public:
  RgbImage(int width, int height, const Rgb& background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  const Rgb& at(int x, int y) const;

  void fill(const Rgb& colour);
  /// Pixels outside the image are left out (clipped), here and below.
  void set(int x, int y, const Rgb& colour);
  /// The square of side 2 r + 1 around (x, y).
  void dot(int x, int y, const Rgb& colour, int r);
  /// Dots of radius r at steps of at most one pixel from (x0, y0) to (x1, y1), each centre
  /// rounded to the nearest pixel.
  void line(double x0, double y0, double x1, double y1, const Rgb& colour, int r = 1);

  /// As writePNG.
  void writePNG(const std::string& path) const;
  /// Makes `image` a width x height RGB image (unsigned char) of these pixels.
  void copyTo(vtkImageData* image) const;

 private:
  int width_, height_;
  std::vector<Rgb> pixels_;  ///< rows from the bottom
};

/// The colour image of an organized frame: its point (u, v) at (u, height - 1 - v), in the
/// point's colour times `brightness` (rounded down), or in `no_depth` when that is given and the
/// point has no depth (z not finite).
RgbImage frameImage(const pcl::PointCloud<pcl::PointXYZRGBA>& frame, double brightness = 1.0,
                    const std::optional<Rgb>& no_depth = std::nullopt);

/// Whether any point with depth has a colour other than black: a depth-only camera's frames
/// (OpenNI2 without a colour stream) are black throughout.
bool hasColour(const pcl::PointCloud<pcl::PointXYZRGBA>& frame);

/// The frame shaded by depth, for frames without colour: grey from 230 (the nearest depth) to 60
/// (the farthest), `no_depth` where z is not finite; laid out as frameImage.
RgbImage depthImage(const pcl::PointCloud<pcl::PointXYZRGBA>& frame, const Rgb& no_depth);

/// The pixels whose entry in `mask` (one per pixel, row-major from the top, as a frame's
/// points) is non-zero take `share` / `of` of `colour` and the rest of their own colour, in
/// integer arithmetic (1 / 1: `colour` itself). Throws Error when the mask has another size.
void markPixels(RgbImage& image, const std::vector<std::uint8_t>& mask, const Rgb& colour,
                int share = 1, int of = 1);

/// The outline of the rectangle from (u0, v0) to (u1, v1) in frame pixels (u0 <= u1, v0 <= v1),
/// `thickness` pixels wide inside it: lines (RgbImage::line, radius 0) along the rows v0 + t
/// and v1 - t and the columns u0 + t and u1 - t for t < thickness.
void outlineRect(RgbImage& image, double u0, double v0, double u1, double v1, const Rgb& colour,
                 int thickness = 1);

}  // namespace grabcut3d::apps
