// The evaluation's boxes: the box around an object's pixels (the OSD suite's), enlarged by its
// size in whole pixels and clipped to the image.

#include <gtest/gtest.h>

#include "grabcut3d/evaluation/prompt_protocol.h"

namespace grabcut3d {
namespace {

TEST(PromptProtocol, BoxAroundPixelsGrowsByItsPixelCountAndStaysInTheImage) {
  const PinholeCamera camera;  // 640 x 480
  // 100 x 50 pixels (bounds included): 15% is 15 and 7.5 pixels each side.
  const BoxPrompt box = boxAroundPixels(camera, 200, 100, 299, 149, 0.15);
  EXPECT_EQ(box.rect.u_min, 185.0);
  EXPECT_EQ(box.rect.u_max, 314.0);
  EXPECT_EQ(box.rect.v_min, 92.5);
  EXPECT_EQ(box.rect.v_max, 156.5);
  EXPECT_EQ(box.camera.fx, camera.fx);
  // At the image's corner: clipped to [0, 639] x [0, 479].
  const BoxPrompt corner = boxAroundPixels(camera, 0, 400, 9, 479, 0.5);
  EXPECT_EQ(corner.rect.u_min, 0.0);
  EXPECT_EQ(corner.rect.u_max, 14.0);
  EXPECT_EQ(corner.rect.v_min, 360.0);
  EXPECT_EQ(corner.rect.v_max, 479.0);
  // No margin: the pixels' own rectangle.
  const BoxPrompt tight = boxAroundPixels(camera, 5, 6, 7, 8, 0.0);
  EXPECT_EQ(tight.rect.u_min, 5.0);
  EXPECT_EQ(tight.rect.v_max, 8.0);
}

}  // namespace
}  // namespace grabcut3d
