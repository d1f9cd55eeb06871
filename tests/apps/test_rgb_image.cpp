// The frame pictures of the tools: a frame without colour (a depth-only camera) is shaded by
// depth, nearer brighter, instead of coming out black.

#include <gtest/gtest.h>

#include <cmath>

#include "rgb_image.h"

namespace grabcut3d::apps {
namespace {

TEST(RgbImage, AFrameWithoutColourIsShadedByDepth) {
  pcl::PointCloud<pcl::PointXYZRGBA> frame(3, 2);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    frame[i].z = 1.0f + 0.5f * float(i);
    frame[i].r = frame[i].g = frame[i].b = 0;
  }
  frame[5].z = std::nanf("");
  EXPECT_FALSE(hasColour(frame));
  const Rgb no_depth{30, 30, 30};
  const RgbImage image = depthImage(frame, no_depth);
  // Row v of the frame is row height - 1 - v of the image.
  EXPECT_EQ(image.at(0, 1)[0], 230);  // the nearest
  EXPECT_EQ(image.at(1, 0)[0], 60);   // the farthest with depth (point 4)
  EXPECT_GT(image.at(1, 1)[0], image.at(2, 1)[0]);
  EXPECT_EQ(image.at(2, 0), no_depth);
  // One coloured point with depth makes it a colour frame; a colour without depth does not.
  frame[5].r = 200;
  EXPECT_FALSE(hasColour(frame));
  frame[2].g = 1;
  EXPECT_TRUE(hasColour(frame));
}

}  // namespace
}  // namespace grabcut3d::apps
