#pragma once

#include "grabcut3d/algorithm/box_prompt.h"

namespace grabcut3d {

/// The camera of a depth frame whose device gave no calibration: a Kinect-class sensor
/// (Kinect v1, Xtion, Astra: about 58 x 45 degrees of view), fx = fy = 525 at 640 x 480, scaled
/// with the width for other resolutions, principal point at the image centre
/// ((width - 1) / 2, (height - 1) / 2), identity pose: the frame's points are in the camera's
/// own coordinates (OpenCV convention, z forward). At 640 x 480 it is PinholeCamera{}.
/// Throws grabcut3d::Error for a size outside [1, 65535].
PinholeCamera kinectCamera(int width = 640, int height = 480);

/// A box in the frame's own pixel coordinates (u right, v down, bounds included), seen by
/// `camera`; validated (validateBoxPrompt), so a rectangle outside the image throws Error.
BoxPrompt pixelBox(const PinholeCamera& camera, const PixelRect& rect);

/// The same box with `rect` clipped to the image, as a box drawn past a frame's edge means:
/// a rectangle wholly outside the image (or invalid otherwise) throws validateBoxPrompt's Error.
BoxPrompt clippedPixelBox(const PinholeCamera& camera, const PixelRect& rect);

}  // namespace grabcut3d
