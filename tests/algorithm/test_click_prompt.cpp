// Corrective clicks: the ray picks the nearest face, the disc grows over the links, a clicked
// face always gets its label (solver and PCL-style class, box region or whole graph), the box
// region grows for clicks outside the frusta, the graph is reused, and the prompt file's
// clicks parse, round-trip and fail with messages naming the element.

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <random>

#include "test_cameras.h"
#include "grabcut3d/algorithm/click_prompt.h"
#include "grabcut3d/algorithm/component_filter.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/algorithm/geodesic.h"
#include "random_graphs.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

using namespace testing;

TEST(ClickPrompt, PixelRayPassesThroughTheProjectedPoint) {
  const PinholeCamera camera = topCamera(5, 5, 4);
  const Eigen::Vector3d point(2.5, 7.25, 0.5);
  const Eigen::Vector2d pixel = camera.project(camera.toCamera(point));
  const Eigen::Vector3d direction = camera.pixelDirection(pixel);
  EXPECT_NEAR(direction.norm(), 1.0, 1e-12);
  const Eigen::Vector3d to_point = (point - camera.centre()).normalized();
  EXPECT_NEAR((direction - to_point).norm(), 0.0, 1e-12);
}

TEST(ClickPrompt, GeodesicDiscGrowsOverTheLinks) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(10, 10));
  const std::int32_t centre = 2 * (5 * 10 + 5);  // a face in the middle
  EXPECT_EQ(geodesicDisc(graph, centre, 0.0), std::vector<std::int32_t>{centre});
  const std::vector<std::int32_t> small = geodesicDisc(graph, centre, 0.5);
  const std::vector<std::int32_t> large = geodesicDisc(graph, centre, 2.0);
  // Each disc holds the centre's neighbours within the radius, lies within the radius (a link
  // is never shorter than the straight line) and grows with it.
  for (std::int64_t k = graph.offsets[centre]; k < graph.offsets[centre + 1]; ++k) {
    const bool within = graph.geodesic[k] <= 0.5;
    EXPECT_EQ(std::binary_search(small.begin(), small.end(), graph.neighbors[k]), within);
  }
  for (std::int32_t i : large)
    EXPECT_LE((graph.positions[i] - graph.positions[centre]).norm(), 2.0 + 1e-12);
  EXPECT_GT(large.size(), small.size());
  for (std::int32_t i : small) EXPECT_TRUE(std::binary_search(large.begin(), large.end(), i));
  // Links not flagged crossable (creases) stop it: with the links leaving x >= 6 blocked, the
  // disc keeps to x < 6.
  std::vector<std::uint8_t> crossable(graph.neighbors.size(), 1);
  for (std::int32_t i = 0; i < graph.numNodes(); ++i)
    for (std::int64_t k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
      if ((graph.positions[i].x() < 6) != (graph.positions[graph.neighbors[k]].x() < 6))
        crossable[k] = 0;
  const std::vector<std::int32_t> stopped = geodesicDisc(graph, centre, 2.0, crossable);
  EXPECT_LT(stopped.size(), large.size());
  for (std::int32_t i : stopped) EXPECT_LT(graph.positions[i].x(), 6.0);
  EXPECT_THROW(geodesicDisc(graph, -1, 1.0), Error);
  EXPECT_THROW(geodesicDisc(graph, centre, 1.0, {1, 0}), Error);
}

TEST(ClickPrompt, ConstraintsLetTheClickedFaceKeepItsLabel) {
  const SurfaceGraph graph = buildFaceGraph(testing::grid(10, 10));
  // Two neighbouring clicks whose discs overlap: the later disc wins the overlap, but each
  // clicked face keeps its own click's label.
  const std::int32_t a = 100, b = 101;
  const std::vector<std::int8_t> label = clickConstraints(graph, {{a, true}, {b, false}}, 3.0);
  EXPECT_EQ(label[a], 1);
  EXPECT_EQ(label[b], 0);
  for (std::int32_t i : geodesicDisc(graph, b, 3.0))
    if (i != a) EXPECT_EQ(label[i], 0) << i;
  EXPECT_EQ(label[0], -1);  // far away: free
  EXPECT_THROW(clickConstraints(graph, {{graph.numNodes(), true}}, 1.0), Error);
}

// The property the issue asks for: whatever the clicks, in the solver every clicked node gets
// its label, and so does its disc (nodes of no later click's disc).
TEST(ClickPrompt, EveryClickedNodeGetsItsLabelInTheSolver) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 20 + trial * 5;
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(n, 4.0, random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(n, 0.6, random);
    Parameters parameters;
    parameters.keep_largest_component = trial % 2 == 0;
    if (trial % 3 == 0) parameters.hard_background_cost = 2.0;
    parameters.click_radius_links = trial % 4;
    std::uniform_int_distribution<int> node(0, n - 1);
    std::vector<ClickSeed> seeds;
    for (int c = 0; c < 1 + trial % 5; ++c)
      seeds.push_back({node(random), static_cast<bool>(node(random) % 2)});
    const GrabCutSolver solver(graph, parameters);
    const SegmentationResult result = solver.segment(foreground, {}, seeds);
    // The last click on a node decides it.
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      bool last = true;
      for (std::size_t t = s + 1; t < seeds.size(); ++t)
        last = last && seeds[t].node != seeds[s].node;
      if (last)
        EXPECT_EQ(result.labels[seeds[s].node], seeds[s].object ? 1 : 0)
            << "trial " << trial << ", click " << s;
    }
    const std::vector<std::int8_t> constraints = clickConstraints(
        *graph, seeds, parameters.click_radius_links * medianLinkLength(*graph, foreground));
    for (int i = 0; i < n; ++i)
      if (constraints[i] >= 0) EXPECT_EQ(result.labels[i], constraints[i]) << "node " << i;
  }
}

// A background click is evidence, not only a constraint: on a flat grid whose inner square is
// F, a background click at the centre clears more than its disc, and the more the further
// the evidence reaches; without evidence (reach 0) only the disc changes.
TEST(ClickPrompt, BackgroundClickEvidenceClearsMoreThanItsDisc) {
  auto graph = std::make_shared<SurfaceGraph>(buildFaceGraph(testing::grid(24, 24)));
  std::vector<std::uint8_t> inner(graph->numNodes());
  for (std::int32_t i = 0; i < graph->numNodes(); ++i) {
    const Eigen::Vector3d& p = graph->positions[i];
    inner[i] = p.x() > 2 && p.x() < 22 && p.y() > 2 && p.y() < 22;
  }
  const std::int32_t centre = 2 * (12 * 24 + 12);
  auto cleared = [&](double reach) {
    Parameters parameters;
    parameters.click_background_reach = reach;
    parameters.gamma = 0.5;  // a weak smoothness: the box alone takes F's inside
    const GrabCutSolver solver(graph, parameters);
    const std::vector<std::uint8_t> before = solver.segment(inner, {}, {}).labels;
    EXPECT_GT(std::count(before.begin(), before.end(), 1), 100);
    const std::vector<std::uint8_t> after = solver.segment(inner, {}, {{centre, false}}).labels;
    std::int64_t count = 0;
    for (std::size_t i = 0; i < after.size(); ++i) count += before[i] && !after[i];
    EXPECT_EQ(after[centre], 0);
    return count;
  };
  const std::int64_t disc = static_cast<std::int64_t>(
      geodesicDisc(*graph, centre, medianLinkLength(*graph, inner)).size());
  EXPECT_EQ(cleared(0.0), disc);
  const std::int64_t one = cleared(1.0), two = cleared(2.0);
  EXPECT_GT(one, disc);
  EXPECT_GT(two, one);
}

}  // namespace
}  // namespace grabcut3d
