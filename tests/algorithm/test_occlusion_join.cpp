// The occlusion join: two pieces of the object whose gap, seen from the box camera, is covered
// by a nearer surface are one object partly hidden, and the component filter keeps them both.

#include <optional>

#include <gtest/gtest.h>

#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/occlusion_join.h"
#include "test_cameras.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

// Seen from above (the box camera at height 10): a wall in two pieces, x in [0, 4] and
// [8, 12], y in [0, 6], at z = 0, and between them a strip x in [4, 8] at z = `strip_height`
// (a can in front of the wall when above it). `right_height` lifts the right piece. With a
// `middle_height` a background surface lies under the strip at that height: the wall going on
// behind it at 0 (a closed mesh has the surface an occluder hides), or the strip's own back. The
// faces are left piece, right piece, strip, middle, in that order (48 each).
struct OccludedWall {
  SurfaceGraph graph;
  std::vector<std::uint8_t> labels, foreground;  // the cut's object: both pieces; F: all
  std::vector<BoxPrompt> boxes;
};

OccludedWall occludedWall(float strip_height, float right_height = 0.0f, bool with_strip = true,
                          std::optional<float> middle_height = std::nullopt) {
  MeshArrays mesh = testing::withAppended(testing::grid(4, 6), testing::grid(4, 6),
                                          Eigen::Vector3f(8, 0, right_height));
  if (with_strip)
    mesh = testing::withAppended(mesh, testing::grid(4, 6), Eigen::Vector3f(4, 0, strip_height));
  if (middle_height)
    mesh = testing::withAppended(mesh, testing::grid(4, 6), Eigen::Vector3f(4, 0, *middle_height));
  OccludedWall wall{buildFaceGraph(mesh), {}, {}, {}};
  const std::int32_t n = wall.graph.numNodes();
  wall.labels.assign(n, 0);
  for (std::int32_t f = 0; f < 96; ++f) wall.labels[f] = 1;
  wall.foreground.assign(n, 1);
  BoxPrompt box;
  box.camera = testing::topCamera(6, 3, 10);
  box.rect = {4, 82, 635, 397};  // the wall's projection
  wall.boxes.push_back(box);
  return wall;
}

std::int64_t count(const std::vector<std::uint8_t>& mask) {
  std::int64_t n = 0;
  for (auto m : mask) n += m;
  return n;
}

std::vector<std::uint8_t> filtered(const OccludedWall& wall, double margin = 1.0,
                                   double continuity = 1.0) {
  const OcclusionJoin join(wall.graph.positions, wall.foreground, wall.boxes, margin, continuity);
  return keepLargestComponent(wall.graph, wall.labels, {}, 0.0, {}, join);
}

TEST(OcclusionJoin, AWallInTwoPiecesBehindANearerSurfaceIsKeptWhole) {
  const OccludedWall wall = occludedWall(2.0f);
  EXPECT_EQ(count(keepLargestComponent(wall.graph, wall.labels)), 48);  // without: one piece
  const std::vector<std::uint8_t> kept = filtered(wall);
  EXPECT_EQ(count(kept), 96);
  for (std::int32_t f = 96; f < wall.graph.numNodes(); ++f) EXPECT_FALSE(kept[f]) << f;
}

TEST(OcclusionJoin, JoinsNothingWhereTheMeshHasTheSurfaceBehindTheOccluder) {
  // The same two pieces and strip, with the wall going on behind the strip: the cut parted the
  // pieces, nothing of the mesh is missing between them.
  EXPECT_EQ(count(filtered(occludedWall(2.0f, 0.0f, true, 0.0f))), 48);
  // Surface behind the front by no more than the margin (a thin occluder's own back) is part of
  // the occluder: the wall behind it is still missing.
  EXPECT_EQ(count(filtered(occludedWall(2.0f, 0.0f, true, 1.5f))), 96);
}

TEST(OcclusionJoin, JoinsNothingWithoutAnOccluderOrADepthJump) {
  // An empty gap: nothing hides anything, the pieces are two objects.
  EXPECT_EQ(count(filtered(occludedWall(0.0f, 0.0f, false))), 48);
  // A background strip level with the pieces: no depth jump, no occlusion.
  EXPECT_EQ(count(filtered(occludedWall(0.0f))), 48);
  // A strip nearer than the pieces by less than the margin.
  EXPECT_EQ(count(filtered(occludedWall(0.5f))), 48);
  // A strip behind the pieces hides nothing.
  EXPECT_EQ(count(filtered(occludedWall(-2.0f))), 48);
}

TEST(OcclusionJoin, ThePiecesMustContinueAtTheDepthWhereTheyDisappear) {
  // The right piece 1.5 nearer than the left one: joined only when continuity allows 1.5.
  const OccludedWall wall = occludedWall(4.0f, 1.5f);
  EXPECT_EQ(count(filtered(wall, 1.0, 1.0)), 48);
  EXPECT_EQ(count(filtered(wall, 1.0, 2.0)), 96);
}

TEST(OcclusionJoin, GroupsAreNamedBySmallestPartAndIgnoreFlecks) {
  const OccludedWall wall = occludedWall(2.0f);
  const OcclusionJoin join(wall.graph.positions, wall.foreground, wall.boxes, 1.0, 1.0);
  EXPECT_TRUE(join.active());
  std::vector<std::int32_t> part(wall.graph.numNodes(), -1);
  for (std::int32_t f = 0; f < 96; ++f) part[f] = f < 48 ? 1 : 0;
  EXPECT_EQ(join.groups(part, 2, {1.0, 1.0}), (std::vector<std::int32_t>{0, 0}));
  // A part lighter than 1% of the heaviest takes no part.
  EXPECT_EQ(join.groups(part, 2, {1.0, 0.001}), (std::vector<std::int32_t>{0, 1}));
  EXPECT_FALSE(OcclusionJoin().active());
  EXPECT_EQ(OcclusionJoin().groups(part, 2, {1.0, 1.0}), (std::vector<std::int32_t>{0, 1}));
}

TEST(OcclusionJoin, BadInputIsNamed) {
  const OccludedWall wall = occludedWall(2.0f);
  EXPECT_THROW(OcclusionJoin(wall.graph.positions, {1, 0}, wall.boxes, 1.0, 1.0), Error);
  EXPECT_THROW(OcclusionJoin(wall.graph.positions, wall.foreground, wall.boxes, 0.0, 1.0), Error);
  const OcclusionJoin join(wall.graph.positions, wall.foreground, wall.boxes, 1.0, 1.0);
  std::vector<std::int32_t> part(wall.graph.numNodes(), -1);
  EXPECT_THROW(join.groups(part, 2, {1.0}), Error);
}

}  // namespace
}  // namespace grabcut3d
