// The box as a constraint on the refinement: an iteration that collapses the object is refused,
// and a box never comes back empty without a fallback reason.

#include <gtest/gtest.h>

#include "flat_scene.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/refinement_guard.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "grabcut3d/algorithm/visibility.h"
#include "test_cameras.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

std::int64_t count(const NodeMask& mask) {
  std::int64_t n = 0;
  for (auto m : mask) n += m;
  return n;
}

// On a flat patch nothing but the distance to B holds the object, so each iteration erodes it
// from the sides: the refinement shrinks the object step by step.
SegmentationResult flatPatch(double gamma, int max_iterations, double collapse_ratio,
                             double fallback_span) {
  const testing::FlatScene scene = testing::flatScene();
  Parameters parameters = testing::flatSceneParameters(0.0);
  parameters.energy.gamma = gamma;
  parameters.energy.gamma_reference_faces = 0.0;  // this gamma for the patch
  parameters.max_iterations = max_iterations;
  parameters.guard.collapse_ratio = collapse_ratio;
  parameters.guard.fallback_span = fallback_span;
  return GrabCutSolver(scene.graph, parameters).segment(Prompt::ofBoxes({testing::flatSceneBox()}));
}

TEST(RefinementGuard, SpanIsTheExtentOfTheLabelsOverTheBoxRegions) {
  const testing::FlatScene scene = testing::flatScene();
  const std::vector<BoxPrompt> boxes = {testing::flatSceneBox()};
  const Parameters::Guard parameters{0.5, 0.2};
  const RefinementGuard guard(scene.graph->positions, scene.foreground, boxes, parameters);
  EXPECT_DOUBLE_EQ(guard.span(scene.foreground), 1.0);  // F spans itself
  // The red patch against F, in pixels (u = x, v = y here): triangle centroids run from 1/3
  // past the patch's first grid line to 1/3 before its last, plus the pixel itself.
  const double third = 1.0 / 3.0;
  EXPECT_NEAR(guard.span(scene.red),
              (19.0 - 11.0 - 2 * third + 1.0) / (25.0 - 5.0 - 2 * third + 1.0), 1e-9);
  EXPECT_EQ(guard.span(NodeMask(scene.foreground.size(), 0)), 0.0);
  EXPECT_TRUE(guard.collapses(0.9, 0.4));
  EXPECT_FALSE(guard.collapses(0.9, 0.5));
  EXPECT_TRUE(guard.leavesBoxUncovered(0.1));
  EXPECT_FALSE(guard.leavesBoxUncovered(0.3));
  // A second, much wider box from the same camera: F is the intersection, and the span is
  // measured against F's extent in each box, so the wide box changes nothing.
  std::vector<BoxPrompt> two = {boxes[0], boxes[0]};
  two[1].rect = {0, 0, 29, 29};
  EXPECT_NEAR(
      RefinementGuard(scene.graph->positions, scene.foreground, two, parameters).span(scene.red),
      guard.span(scene.red), 1e-12);
  // Without boxes every span is 1: neither rule fires on click-only prompts.
  const std::vector<BoxPrompt> none;
  EXPECT_EQ(
      RefinementGuard(scene.graph->positions, scene.foreground, none, parameters).span(scene.red),
      1.0);
}

// A plate at depth 1 framed by the box, and a smaller one at depth 2 wholly behind it.
TEST(RefinementGuard, TheVisibleSpanCountsOnlyWhatTheBoxCameraSees) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& [depth, count] : {std::pair{1.0, 20}, std::pair{2.0, 10}})
    for (int i = 0; i < count; ++i)
      for (int j = 0; j < count; ++j)
        points.emplace_back((i - count / 2) * 0.02, (j - count / 2) * 0.02, depth);
  BoxPrompt box;
  box.camera.width = box.camera.height = 100;
  box.camera.fx = box.camera.fy = 100, box.camera.cx = box.camera.cy = 49.5;
  box.rect = {29, 29, 68, 68};  // the near plate: x, y in [-0.2, 0.18] at depth 1
  const std::vector<BoxPrompt> boxes = {box};
  const NodeMask all(points.size(), 1);
  NodeMask near(points.size(), 0), far(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) (i < 400 ? near : far)[i] = 1;
  Parameters::Guard parameters{0.5, 0.2};
  parameters.visible_span = false;
  const std::vector<NodeMask> in_view = visibleInEachBox(points, all, boxes, 0.05);
  const RefinementGuard whole(points, all, boxes, parameters, in_view);
  EXPECT_NEAR(whole.span(far), 10.0 / 39.0, 1e-9);  // the hidden plate's extent, in pixels
  parameters.visible_span = true;
  const RefinementGuard seen(points, all, boxes, parameters, in_view);
  EXPECT_EQ(seen.span(far), 0.0);  // nothing of it is seen: the box is left uncovered
  EXPECT_TRUE(seen.leavesBoxUncovered(seen.span(far)));
  EXPECT_DOUBLE_EQ(seen.span(near), 1.0);
  EXPECT_DOUBLE_EQ(seen.span(all), 1.0);
  // Without masks every node of F counts, as without the rule.
  EXPECT_DOUBLE_EQ(RefinementGuard(points, all, boxes, parameters).span(far), whole.span(far));
  // One mask per box, or none.
  const std::vector<NodeMask> two_masks = {in_view[0], in_view[0]};
  EXPECT_THROW(RefinementGuard(points, all, boxes, parameters, two_masks), Error);
}

TEST(RefinementGuard, AnIterationThatCollapsesTheObjectIsNotTaken) {
  // Unguarded, gamma 5 erodes the patch to nothing in ten iterations.
  const SegmentationResult unguarded = flatPatch(5.0, 10, 0.0, 0.0);
  EXPECT_EQ(count(unguarded.labels), 0);
  EXPECT_TRUE(unguarded.fallback.empty());
  // A strict guard refuses the first iteration that shrinks the span by more than 5%, and keeps
  // the labels before it: those of a refinement capped one iteration earlier.
  const SegmentationResult guarded = flatPatch(5.0, 10, 0.95, 0.0);
  ASSERT_GT(guarded.refused_iteration, 1);
  EXPECT_EQ(guarded.iterations, guarded.refused_iteration);
  EXPECT_EQ(
      guarded.fallback.rfind("collapse: iteration " + std::to_string(guarded.refused_iteration), 0),
      0u)
      << guarded.fallback;
  const SegmentationResult before = flatPatch(5.0, guarded.refused_iteration - 1, 0.0, 0.0);
  EXPECT_EQ(guarded.labels, before.labels);
  EXPECT_GT(count(guarded.labels), 0);
  EXPECT_EQ(guarded.energy_per_iteration.size(), before.energy_per_iteration.size());
}

TEST(RefinementGuard, ABoxNeverReturnsAnEmptyObjectWithoutAFallbackReason) {
  // The erosion with the fallback alone: the widest iteration (the first) is taken.
  const SegmentationResult widest = flatPatch(5.0, 10, 0.0, 0.2);
  EXPECT_EQ(widest.labels, flatPatch(5.0, 1, 0.0, 0.0).labels);
  EXPECT_EQ(widest.fallback.rfind("empty: ", 0), 0u) << widest.fallback;
  EXPECT_NE(widest.fallback.find("widest iteration"), std::string::npos) << widest.fallback;
  // At the default gamma the cheapest cut of a flat patch is no object at all, from the first
  // cut on: the box's region is taken (F is one part, so all of it).
  const SegmentationResult region = flatPatch(150.0, 10, 0.5, 0.2);
  EXPECT_EQ(count(region.labels), region.initial_foreground);
  EXPECT_NE(region.fallback.find("the box's region"), std::string::npos) << region.fallback;
  // Over smoothness weights from weak to strong, with the library's guard: never empty, and
  // where the labels are not the last cut's there is a reason.
  for (double gamma : {0.5, 2.0, 5.0, 20.0, 150.0, 1000.0}) {
    Parameters defaults;
    const SegmentationResult r =
        flatPatch(gamma, defaults.max_iterations, defaults.guard.collapse_ratio,
                  defaults.guard.fallback_span);
    EXPECT_GT(r.object_nodes, 0) << "gamma " << gamma;
    EXPECT_EQ(r.object_nodes, count(r.labels));
  }
  // Switched off, the empty answer comes back as it is, with no reason.
  const SegmentationResult off = flatPatch(150.0, 10, 0.0, 0.0);
  EXPECT_EQ(off.object_nodes, 0);
  EXPECT_TRUE(off.fallback.empty());
}

TEST(RefinementGuard, TheBoxRegionIsTheSameAnswerHoweverLongTheRefinement) {
  // Two flat sheets apart, x in [0, 10] and [12, 30], y in [0, 20], under the flat scene's box
  // [5, 25]^2: F is two parts. At the default gamma the first cut is empty, so the answer is
  // the box's region, weighed by its own data term: a refinement allowed ten cuts must not go
  // on from the emptied F and weigh the region by that.
  const MeshArrays mesh = testing::withAppended(testing::grid(10, 20), testing::grid(18, 20),
                                                Eigen::Vector3f(12, 0, 0));
  const auto graph = std::make_shared<SurfaceGraph>(buildFaceGraph(mesh));
  const BoxPrompt box = testing::flatSceneBox();
  const NodeMask inside = insideAllFrusta(graph->positions, {box});
  std::vector<SegmentationResult> results;
  for (int iterations : {1, 10}) {
    Parameters parameters;
    parameters.max_iterations = iterations;
    results.push_back(GrabCutSolver(graph, parameters).segment(Prompt::ofBoxes({box})));
    const SegmentationResult& r = results.back();
    EXPECT_NE(r.fallback.find("the box's region"), std::string::npos) << r.fallback;
    EXPECT_GT(r.object_nodes, 0) << iterations << " iterations";
    EXPECT_EQ(r.iterations, 1) << "no cut after the one that left the box uncovered";
    for (std::int32_t f = 0; f < graph->numNodes(); ++f)
      if (!inside[f]) EXPECT_FALSE(r.labels[f]) << f;
  }
  EXPECT_EQ(results[0].labels, results[1].labels);
  EXPECT_DOUBLE_EQ(results[0].energy, results[1].energy);
}

}  // namespace
}  // namespace grabcut3d
