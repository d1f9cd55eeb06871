// Visibility from the box cameras: a surface hidden behind a nearer one is not visible, one
// beside it is, and every box gets its own depth buffer.

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/visibility.h"

namespace grabcut3d {
namespace {

// A camera at the origin looking along +z, 100 x 100 pixels, fx = fy = 100.
BoxPrompt boxOver(double u0, double v0, double u1, double v1) {
  BoxPrompt box;
  box.camera.width = 100, box.camera.height = 100;
  box.camera.fx = box.camera.fy = 100, box.camera.cx = box.camera.cy = 49.5;
  box.rect = {u0, v0, u1, v1};
  return box;
}

// Points on a square lattice of side `count` * `step` centred on the axis, at depth z,
// shifted by `dx` along x.
void addPlate(std::vector<Eigen::Vector3d>& points, double z, double dx, int count, double step) {
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < count; ++j)
      points.emplace_back(dx + (i - count / 2) * step, (j - count / 2) * step, z);
}

TEST(Visibility, TheNearerPlateHidesTheFarOne) {
  std::vector<Eigen::Vector3d> points;
  addPlate(points, 1.0, 0.0, 20, 0.02);  // 400 points, 0.4 wide at depth 1
  addPlate(points, 2.0, 0.0, 20, 0.04);  // behind it, covering the same view
  const std::vector<std::uint8_t> all(points.size(), 1);
  const std::vector<std::uint8_t> visible =
      visibleInBoxes(points, all, {boxOver(0, 0, 99, 99)}, 0.05);
  int near = 0, far = 0;
  for (std::size_t i = 0; i < points.size(); ++i) (i < 400 ? near : far) += visible[i];
  EXPECT_EQ(near, 400);
  EXPECT_LT(far, 40);  // at most the plate edges' cells
}

TEST(Visibility, PointsBesideTheNearSurfaceOrOutsideTheBoxAreNotHidden) {
  std::vector<Eigen::Vector3d> points;
  addPlate(points, 1.0, -0.2, 10, 0.02);  // left half of the view
  addPlate(points, 2.0, 0.4, 10, 0.04);   // right, farther, beside it
  const std::vector<std::uint8_t> all(points.size(), 1);
  std::vector<std::uint8_t> visible = visibleInBoxes(points, all, {boxOver(0, 0, 99, 99)}, 0.05);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_TRUE(visible[i]) << i;
  // Only candidates count, and only inside the rectangle.
  std::vector<std::uint8_t> some = all;
  some[0] = 0;
  visible = visibleInBoxes(points, some, {boxOver(0, 0, 49, 99)}, 0.05);
  EXPECT_FALSE(visible[0]);
  EXPECT_FALSE(visible[150]);  // on the right plate, outside the left-half rectangle
  EXPECT_TRUE(visible[5]);
}

TEST(Visibility, AnyBoxThatSeesAPointMakesItVisible) {
  std::vector<Eigen::Vector3d> points;
  addPlate(points, 1.0, 0.0, 20, 0.02);
  addPlate(points, 2.0, 0.0, 20, 0.04);
  BoxPrompt from_behind = boxOver(0, 0, 99, 99);
  // The same camera turned around and moved to z = 3, looking back along -z.
  from_behind.camera.world_to_camera << -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 3, 0, 0, 0, 1;
  const std::vector<std::uint8_t> all(points.size(), 1);
  const std::vector<std::uint8_t> visible =
      visibleInBoxes(points, all, {boxOver(0, 0, 99, 99), from_behind}, 0.05);
  int count = 0;
  for (std::uint8_t v : visible) count += v;
  EXPECT_GT(count, 780);  // near plate from the front, far plate from behind
  // Box by box: the front sees the near plate, the back the far one; the union is the above.
  const std::vector<std::vector<std::uint8_t>> each =
      visibleInEachBox(points, all, {boxOver(0, 0, 99, 99), from_behind}, 0.05);
  ASSERT_EQ(each.size(), 2u);
  int front_near = 0, back_far = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    (i < 400 ? front_near : back_far) += i < 400 ? each[0][i] : each[1][i];
    EXPECT_EQ(visible[i], each[0][i] | each[1][i]) << i;
  }
  EXPECT_EQ(front_near, 400);
  EXPECT_GT(back_far, 380);
  EXPECT_THROW(visibleInBoxes(points, std::vector<std::uint8_t>(3, 1), {}, 0.05), Error);
  EXPECT_THROW(visibleInBoxes(points, all, {}, -1.0), Error);
}

// The depth reach: the box frames a plate 0.4 wide at depth 1 (its rectangle 0.41 wide there);
// what lies within reach x 0.41 behind the surface seen is kept, what lies farther is dropped,
// and what lies outside the rectangle is never dropped.
TEST(Visibility, TheDepthReachDropsWhatLiesFarBehindTheSurfaceSeen) {
  std::vector<Eigen::Vector3d> points;
  addPlate(points, 1.0, 0.0, 20, 0.02);  // 0..399: the plate seen, 0.4 wide
  addPlate(points, 1.3, 0.0, 10, 0.04);  // 400..499: its back, 0.3 behind
  addPlate(points, 2.0, 0.0, 10, 0.04);  // 500..599: far behind, 1.0
  points.emplace_back(3.0, 0.0, 3.0);    // 600: beside the box's rectangle, far away
  const std::vector<std::uint8_t> all(points.size(), 1);
  const std::vector<BoxPrompt> box = {boxOver(29.5, 29.5, 69.5, 69.5)};  // 41 px: 0.41 at z 1
  EXPECT_NEAR(boxSizeAtDepth(box.front(), 1.0), 0.41, 1e-9);
  auto count = [&](const std::vector<std::uint8_t>& kept, std::size_t begin, std::size_t end) {
    int n = 0;
    for (std::size_t i = begin; i < end; ++i) n += kept[i];
    return n;
  };
  const std::vector<std::uint8_t> reach_1 = withinDepthReach(points, all, box, 1.0);
  EXPECT_EQ(count(reach_1, 0, 400), 400);
  EXPECT_EQ(count(reach_1, 400, 500), 100);  // 0.3 behind, within 0.41
  EXPECT_EQ(count(reach_1, 500, 600), 0);    // 1.0 behind
  EXPECT_TRUE(reach_1[600]);
  const std::vector<std::uint8_t> reach_half = withinDepthReach(points, all, box, 0.5);
  EXPECT_EQ(count(reach_half, 400, 500), 0);  // 0.3 behind, beyond 0.2
  const std::vector<std::uint8_t> reach_3 = withinDepthReach(points, all, box, 3.0);
  EXPECT_EQ(count(reach_3, 0, 601), 601);
  // Non-candidates stay out; a second box limits too (every box must see it near).
  std::vector<std::uint8_t> some = all;
  some[0] = 0;
  EXPECT_FALSE(withinDepthReach(points, some, box, 3.0)[0]);
  EXPECT_THROW(withinDepthReach(points, all, box, 0.0), Error);
  EXPECT_THROW(withinDepthReach(points, std::vector<std::uint8_t>(3, 1), box, 1.0), Error);
}

// The hidden reach: beyond the reach only what the camera cannot see leaves. A plate hidden far
// behind the plate seen goes; a wall as far behind, seen beside the plate, stays.
TEST(Visibility, TheHiddenReachDropsOnlyWhatTheCameraCannotSee) {
  std::vector<Eigen::Vector3d> points;
  addPlate(points, 1.0, 0.0, 20, 0.02);   // 0..399: the plate seen, 0.4 wide
  addPlate(points, 2.0, 0.0, 10, 0.04);   // 400..499: hidden behind it, 1.0 behind
  addPlate(points, 2.0, 0.7, 5, 0.04);    // 500..524: as far, seen beside the plate
  addPlate(points, 1.3, -0.45, 5, 0.04);  // 525..549: beside it, within the reach
  const std::vector<std::uint8_t> all(points.size(), 1);
  const std::vector<BoxPrompt> box = {boxOver(0, 0, 99, 99)};  // 1.0 wide at z 1
  auto count = [&](const std::vector<std::uint8_t>& kept, std::size_t begin, std::size_t end) {
    int n = 0;
    for (std::size_t i = begin; i < end; ++i) n += kept[i];
    return n;
  };
  const std::vector<std::uint8_t> hidden = withinHiddenReach(points, all, box, 0.5, 0.05);
  EXPECT_EQ(count(hidden, 0, 400), 400);
  EXPECT_LE(count(hidden, 400, 500), 10);  // at most the plate edges' cells
  EXPECT_EQ(count(hidden, 500, 525), 25);  // seen: a plain reach drops it
  EXPECT_EQ(count(hidden, 525, 550), 25);
  const std::vector<std::uint8_t> plain = withinDepthReach(points, all, box, 0.5);
  EXPECT_EQ(count(plain, 500, 525), 0);
  // Within the reach even what is hidden stays; non-candidates stay out.
  EXPECT_EQ(count(withinHiddenReach(points, all, box, 1.5, 0.05), 0, 550), 550);
  std::vector<std::uint8_t> some = all;
  some[0] = 0;
  EXPECT_FALSE(withinHiddenReach(points, some, box, 0.5, 0.05)[0]);
  EXPECT_THROW(withinHiddenReach(points, all, box, 0.0, 0.05), Error);
  EXPECT_THROW(withinHiddenReach(points, all, box, 0.5, -1.0), Error);
}

// The component filter's factors: 1 where a box sees the point, the hidden weight behind the
// nearer plate; none at all at weight 1 or without boxes.
TEST(Visibility, FactorsWeighTheHiddenPointsOnly) {
  std::vector<Eigen::Vector3d> points;
  addPlate(points, 1.0, 0.0, 20, 0.02);
  addPlate(points, 2.0, 0.0, 20, 0.04);
  const std::vector<std::uint8_t> all(points.size(), 1);
  const std::vector<BoxPrompt> boxes = {boxOver(0, 0, 99, 99)};
  const std::vector<std::uint8_t> visible = visibleInBoxes(points, all, boxes, 0.05);
  const std::vector<double> factors = visibilityFactors(points, all, boxes, 0.05, 0.25);
  ASSERT_EQ(factors.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(factors[i], visible[i] ? 1.0 : 0.25) << "point " << i;
  EXPECT_TRUE(visibilityFactors(points, all, boxes, 0.05, 1.0).empty());
  EXPECT_TRUE(visibilityFactors(points, all, {}, 0.05, 0.25).empty());
}

}  // namespace
}  // namespace grabcut3d
