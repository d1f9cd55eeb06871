#include "frame_image.h"

#include <algorithm>
#include <cmath>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/io/mesh_io.h"
#include "grabcut3d/viewer/scene_view.h"

namespace grabcut3d::cli {

void writeFrameImage(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& frame,
                     const std::vector<std::uint8_t>& object, const PixelRect& box) {
  const int width = int(frame.width), height = int(frame.height);
  if (object.size() != frame.size())
    throw Error(path + ": " + std::to_string(object.size()) + " labels for a frame of " +
                std::to_string(frame.size()) + " pixels");
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  auto put = [&](int u, int v, const Rgb& colour) {
    // VTK images start at the bottom row.
    unsigned char* out = pixels + 3 * (std::size_t(height - 1 - v) * width + u);
    std::copy(colour.begin(), colour.end(), out);
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = std::size_t(v) * width + u;
      const auto& p = frame[i];
      Rgb colour{p.r, p.g, p.b};
      if (!std::isfinite(p.z)) colour = {30, 30, 30};
      if (object[i]) {
        for (int c = 0; c < 3; ++c)
          colour[c] = static_cast<unsigned char>((colour[c] + 2 * kObjectColour[c]) / 3);
      }
      put(u, v, colour);
    }
  }
  // The box, two pixels wide, clipped to the image.
  const int u0 = std::clamp(int(std::lround(box.u_min)), 0, width - 1);
  const int u1 = std::clamp(int(std::lround(box.u_max)), 0, width - 1);
  const int v0 = std::clamp(int(std::lround(box.v_min)), 0, height - 1);
  const int v1 = std::clamp(int(std::lround(box.v_max)), 0, height - 1);
  for (int t = 0; t < 2; ++t) {
    for (int u = u0; u <= u1; ++u) {
      put(u, std::min(v0 + t, height - 1), kBoxColours[0]);
      put(u, std::max(v1 - t, 0), kBoxColours[0]);
    }
    for (int v = v0; v <= v1; ++v) {
      put(std::min(u0 + t, width - 1), v, kBoxColours[0]);
      put(std::max(u1 - t, 0), v, kBoxColours[0]);
    }
  }
  writeFileAtomically(path, [&](const std::string& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(image);
    writer->Write();
    if (writer->GetErrorCode() != 0) throw Error(path + ": cannot write the PNG image");
  });
}

}  // namespace grabcut3d::cli
