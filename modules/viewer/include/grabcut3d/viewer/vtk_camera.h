#pragma once

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"

class vtkCamera;

namespace grabcut3d {

/// Between a vtkCamera in a window of width x height pixels and the library's pinhole camera
/// (OpenCV convention: x right, y down, z forward; see box_prompt.h).
///
/// Pixel convention. VTK display coordinates start at the bottom-left corner of the window with
/// y up, and the pixel with index (i, j) (VTK event positions, the z-buffer) covers the square
/// [i, i+1] x [j, j+1]. The library puts pixel centres at integer (u, v) with v down from the top
/// row, so that pixel has centre (u, v) = (i, height - 1 - j) and
///   u = x_display - 0.5,   v = height - 0.5 - y_display.
/// With this convention a centred VTK camera has cx = width / 2 - 0.5 and cy = height / 2 - 0.5
/// (319.5, 239.5 for 640 x 480), as in the library's default camera.

/// The library pixel of a VTK display point (x, y), and back.
Eigen::Vector2d pixelFromDisplay(double x, double y, int height);
Eigen::Vector2d displayFromPixel(const Eigen::Vector2d& pixel, int height);

/// The rectangle spanned by two VTK event positions (pixel indices from the bottom-left, in any
/// order), both corner pixels included.
PixelRect rectFromEventPositions(int x0, int y0, int x1, int y1, int height);

/// The pinhole camera that maps world points to the same pixels as `camera` does in a width x
/// height window: world_to_camera is VTK's view transform with y and z negated; fx, fy, cx, cy
/// come from its projection matrix (view angle, either vertical or horizontal, window centre and
/// any user transform that scales or shifts the image). Throws Error for a parallel projection,
/// a projection that is not a pinhole (off-axis shear) or a non-positive window size.
PinholeCamera pinholeFromVtkCamera(vtkCamera* camera, int width, int height);

/// A box drawn in a width x height window looking through `camera` (no depth range).
BoxPrompt boxPromptFromVtkCamera(vtkCamera* camera, int width, int height, const PixelRect& rect);

/// The inverse: sets `camera` (position, focal point `focal_distance` ahead, view up, vertical
/// view angle from fy, window centre from cx and cy, and a user transform scaling x when
/// fx != fy) so that, in a pinhole.width x pinhole.height window, it projects like `pinhole`.
/// The clipping range is left to the renderer. Throws Error when world_to_camera is not a
/// rotation and translation (VTK cameras are rigid and right-handed) or focal_distance <= 0.
void applyPinholeToVtkCamera(const PinholeCamera& pinhole, vtkCamera* camera,
                             double focal_distance = 1.0);

}  // namespace grabcut3d
