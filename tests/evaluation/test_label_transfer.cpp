#include <gtest/gtest.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/evaluation/label_transfer.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

TEST(LabelTransfer, VertexIsObjectWhenAtLeastHalfItsFacesAre) {
  // 1x1 grid: faces {0,1,3} and {0,3,2}; vertices 0 and 3 are on both faces.
  const MeshArrays mesh = testing::grid(1, 1);
  const std::vector<std::uint8_t> v = vertexMaskFromFaces(mesh, {1, 0});
  EXPECT_EQ(v, (std::vector<std::uint8_t>{1, 1, 0, 1}));  // ties (0 and 3) go to the object
  EXPECT_EQ(vertexMaskFromFaces(mesh, {0, 0}), (std::vector<std::uint8_t>{0, 0, 0, 0}));
  MeshArrays with_isolated = mesh;
  with_isolated.points.emplace_back(5.0f, 5.0f, 0.0f);
  EXPECT_EQ(vertexMaskFromFaces(with_isolated, {1, 1}).back(), 0);
  EXPECT_THROW(vertexMaskFromFaces(mesh, {1}), Error);
}

TEST(LabelTransfer, FaceIsObjectWhenMostOfItsVerticesAre) {
  const MeshArrays mesh = testing::grid(1, 1);
  EXPECT_EQ(faceMaskFromVertices(mesh, {1, 1, 0, 0}), (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(faceMaskFromVertices(mesh, {1, 0, 0, 1}), (std::vector<std::uint8_t>{1, 1}));
  EXPECT_THROW(faceMaskFromVertices(mesh, {1}), Error);
}

TEST(LabelTransfer, AssemblePartsResolvesOverlapsAndGaps) {
  // Part 0 claims faces 0-2, part 1 claims 2-3: face 2 goes to the smaller claim, face 4 to
  // nobody.
  const std::vector<std::int32_t> labels = assembleParts({{1, 1, 1, 0, 0}, {0, 0, 1, 1, 0}}, 5, 2);
  EXPECT_EQ(labels, (std::vector<std::int32_t>{0, 0, 1, 1, 2}));
  // Equal claims: the lower id.
  EXPECT_EQ(assembleParts({{1, 1}, {1, 1}}, 2, 9), (std::vector<std::int32_t>{0, 0}));
  EXPECT_THROW(assembleParts({{1}}, 2, 0), Error);
}

}  // namespace
}  // namespace grabcut3d
