#pragma once

#include <vector>

#include <Eigen/Core>

#include "grabcut3d/algorithm/box_prompt.h"

namespace grabcut3d {

/// The evaluation's way of drawing boxes as a user would (docs/evaluation.md).

/// A 640 x 480 camera (fx = fy = 525, cx = 319.5, cy = 239.5) at `eye` looking at `target`, with
/// image "up" (-y of the camera) as close to `up` as possible. Throws grabcut3d::Error when eye
/// and target coincide.
PinholeCamera lookAtCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                           const Eigen::Vector3d& up);

/// The box moved by (du, dv) times its width and height and scaled about its centre by
/// `scale`, clipped to the image.
BoxPrompt jitterBox(const BoxPrompt& box, double du, double dv, double scale);

/// The fixed set of jitters of the robustness protocol: moves of +-10% along u and v, scales
/// of 0.9 and 1.1, and the four diagonal moves of 7% combined with a 0.9 or 1.1 scale.
struct Jitter {
  double du = 0, dv = 0, scale = 1;
};
std::vector<Jitter> jitterSet();

}  // namespace grabcut3d
