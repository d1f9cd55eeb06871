// Box prompts and frusta: projections computed by hand, depth ranges, the intersection of
// several boxes, and the validation messages.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "grabcut3d/algorithm/box_prompt.h"
#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {
namespace {

BoxPrompt centredBox() {
  BoxPrompt box;  // identity pose, 640 x 480, f = 525, c = (319.5, 239.5)
  box.rect = {300, 200, 400, 260};
  return box;
}

TEST(BoxPrompt, ProjectsLikeOpenCv) {
  const PinholeCamera camera;
  // u = 525 * 0.1 / 2 + 319.5 = 345.75, v = 525 * -0.2 / 2 + 239.5 = 187.
  const Eigen::Vector2d pixel = camera.project(camera.toCamera({0.1, -0.2, 2.0}));
  EXPECT_DOUBLE_EQ(pixel.x(), 345.75);
  EXPECT_DOUBLE_EQ(pixel.y(), 187.0);
}

TEST(BoxPrompt, PoseMovesTheCamera) {
  BoxPrompt box = centredBox();
  // A camera 3 m along world -x looking along +x (camera z = world x, camera x = world -y...):
  Eigen::Matrix3d rotation;
  rotation << 0, -1, 0,  //
      0, 0, -1,          //
      1, 0, 0;
  box.camera.world_to_camera.topLeftCorner<3, 3>() = rotation;
  box.camera.world_to_camera.topRightCorner<3, 1>() = rotation * Eigen::Vector3d(3, 0, 0);
  EXPECT_TRUE(box.camera.centre().isApprox(Eigen::Vector3d(-3, 0, 0)));
  // World (0, -0.1, 0) -> camera (0.1, 0, 3) -> u = 525 * 0.1 / 3 + 319.5 = 337.0, v = 239.5.
  const Eigen::Vector2d pixel = box.camera.project(box.camera.toCamera({0, -0.1, 0}));
  EXPECT_NEAR(pixel.x(), 337.0, 1e-9);
  EXPECT_NEAR(pixel.y(), 239.5, 1e-9);
  EXPECT_TRUE(box.contains({0, -0.1, 0}));
  EXPECT_FALSE(box.contains({-6, -0.1, 0}));  // behind the camera
}

TEST(BoxPrompt, ContainsOnlyWhatProjectsIntoTheRectangleInFront) {
  const BoxPrompt box = centredBox();
  EXPECT_TRUE(box.contains({0.1, -0.2 * 0.0, 2.0}));  // u = 345.75, v = 239.5
  EXPECT_FALSE(box.contains({0.1, -0.2, 2.0}));       // v = 187 < 200
  EXPECT_FALSE(box.contains({-0.1, 0.0, -2.0}));      // projects inside, but c.z < 0
  EXPECT_FALSE(box.contains({0.0, 0.0, 0.0}));        // c.z = 0
  // Bounds are inclusive: x = 0.25 at z = 1 lands exactly on u = 131.25 + 319.5 = 450.75.
  BoxPrompt wide = box;
  wide.rect.u_max = 450.75;
  EXPECT_TRUE(wide.contains({0.25, 0.0, 1.0}));
  EXPECT_FALSE(wide.contains({0.2501, 0.0, 1.0}));
}

TEST(PixelRect, ContainsItsBoundsAndNothingBeyond) {
  const PixelRect rect{10, 20, 30, 40};
  EXPECT_TRUE(rect.contains({10, 20}));
  EXPECT_TRUE(rect.contains({30, 40}));
  EXPECT_TRUE(rect.contains({20, 30}));
  EXPECT_FALSE(rect.contains({9.999, 30}));
  EXPECT_FALSE(rect.contains({30.001, 30}));
  EXPECT_FALSE(rect.contains({20, 19.999}));
  EXPECT_FALSE(rect.contains({20, 40.001}));
  EXPECT_FALSE(rect.contains({std::nan(""), 30}));
}

TEST(BoxPrompt, DepthRangeLimitsTheFrustum) {
  BoxPrompt box = centredBox();
  box.depth = std::make_pair(1.0, 2.0);
  EXPECT_TRUE(box.contains({0.05, 0.0, 1.5}));
  EXPECT_FALSE(box.contains({0.1, 0.0, 3.0}));
  EXPECT_FALSE(box.contains({0.02, 0.0, 0.5}));
}

TEST(BoxPrompt, SeveralBoxesIntersect) {
  const BoxPrompt front = centredBox();
  BoxPrompt side = front;  // the same camera, a rectangle that keeps only u >= 350
  side.rect.u_min = 350;
  const std::vector<Eigen::Vector3d> points = {{0.1, 0.0, 2.0},    // u = 345.75: in front only
                                               {0.2, 0.0, 2.0},    // u = 372: in both
                                               {0.2, 0.0, -2.0}};  // behind: in neither
  EXPECT_EQ(insideAllFrusta(points, {front}), (std::vector<std::uint8_t>{1, 1, 0}));
  EXPECT_EQ(insideAllFrusta(points, {front, side}), (std::vector<std::uint8_t>{0, 1, 0}));
  EXPECT_THROW(insideAllFrusta(points, {}), Error);
}

void expectInvalid(const BoxPrompt& box, const std::string& phrase) {
  try {
    validateBoxPrompt(box, 3);
    FAIL() << "expected an error containing '" << phrase << "'";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("box 3"), std::string::npos) << message;
    EXPECT_NE(message.find(phrase), std::string::npos) << message;
  }
}

TEST(BoxPrompt, InvalidBoxesAreNamed) {
  BoxPrompt box = centredBox();
  EXPECT_NO_THROW(validateBoxPrompt(box));
  box.camera.fx = 0;
  expectInvalid(box, "fx");
  box = centredBox();
  box.camera.world_to_camera.topLeftCorner<3, 3>().setZero();
  expectInvalid(box, "singular");
  box = centredBox();
  box.camera.world_to_camera(3, 0) = 1;
  expectInvalid(box, "last row");
  box = centredBox();
  std::swap(box.rect.u_min, box.rect.u_max);
  expectInvalid(box, "inverted");
  box = centredBox();
  box.rect.v_max = box.rect.v_min;
  expectInvalid(box, "zero-size");
  box = centredBox();
  box.rect = {700, 10, 800, 20};
  expectInvalid(box, "outside");
  box = centredBox();
  box.depth = std::make_pair(2.0, 1.0);
  expectInvalid(box, "depth");
  box = centredBox();
  box.camera.width = 0;
  expectInvalid(box, "width");
}

TEST(BoxAroundPixels, GrowsByItsPixelCountAndStaysInTheImage) {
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

TEST(BoxAroundPoints, BoundsTheProjectionsInFrontEnlargedAndClipped) {
  const PinholeCamera camera;  // 640 x 480, fx = fy = 525, principal point (319.5, 239.5)
  // Two points in front project to (319.5 +- 52.5, 239.5); one behind the camera is left out.
  const std::vector<Eigen::Vector3d> points = {{-0.1, 0, 1}, {0.1, 0, 1}, {5, 5, -1}};
  const BoxPrompt box = boxAroundPoints(camera, points, 0.5);
  EXPECT_DOUBLE_EQ(box.rect.u_min, 319.5 - 52.5 - 52.5);
  EXPECT_DOUBLE_EQ(box.rect.u_max, 319.5 + 52.5 + 52.5);
  EXPECT_DOUBLE_EQ(box.rect.v_min, 239.5);
  EXPECT_DOUBLE_EQ(box.rect.v_max, 239.5);
  // Far off to the side: clipped to the image.
  const BoxPrompt clipped = boxAroundPoints(camera, {{-1, 0, 1}, {0, 0, 1}}, 0.0);
  EXPECT_EQ(clipped.rect.u_min, 0.0);
  EXPECT_DOUBLE_EQ(clipped.rect.u_max, 319.5);
  EXPECT_THROW(boxAroundPoints(camera, {{0, 0, -1}}, 0.1), Error);
}

}  // namespace
}  // namespace grabcut3d
