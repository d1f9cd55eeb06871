// Cancelling a segmentation: a token set before segment(), or while it runs (by a stage listener
// at a chosen stage, so that the test does not depend on timing), stops it with Cancelled before
// any later stage starts, and the next segment() on the same solver gives the labels of a run
// that was never cancelled. The solvers' own polls: test_max_flow_solvers.cpp; GrabCut3DMesh's
// region and adjacency: tests/mesh.

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cancelling_listener.h"
#include "grabcut3d/algorithm/cancel_token.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/edge_weights.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

TEST(CancelPoll, ReadsTheFlagOnTheFirstPollAndThenOncePerPeriod) {
  CancelToken token;
  CancelPoll poll(token, 3);
  poll.poll();  // reads the flag: not set
  token.cancel();
  EXPECT_NO_THROW(poll.poll());  // within the period: the flag is not read
  EXPECT_NO_THROW(poll.poll());
  EXPECT_THROW(poll.poll(), Cancelled);

  CancelToken set_before;
  set_before.cancel();
  CancelPoll first(set_before);
  EXPECT_THROW(first.poll(), Cancelled);
}

TEST(CancelToken, CopiesShareTheFlagAndCancelledIsAnError) {
  const CancelToken token;
  const CancelToken copy = token;
  EXPECT_FALSE(token.cancelled());
  copy.cancel();
  EXPECT_TRUE(token.cancelled());
  EXPECT_THROW(token.throwIfCancelled(), Error);  // callers that catch Error see it too
  EXPECT_FALSE(CancelToken().cancelled());        // a fresh token starts clear
}

/// A 40 x 30 grid with a raised plateau and F a rectangle around it: the refinement runs
/// several iterations, so every stage is heard more than once.
struct PlateauScene {
  std::shared_ptr<SurfaceGraph> graph;
  NodeMask foreground;
  PlateauScene() {
    MeshArrays mesh = testing::grid(40, 30);
    for (auto& p : mesh.points)
      if (p.x() >= 12 && p.x() <= 24 && p.y() >= 9 && p.y() <= 20) p.z() = 4.0f;
    graph = std::make_shared<SurfaceGraph>(buildFaceGraph(mesh));
    foreground.assign(graph->numNodes(), 0);
    for (std::int32_t f = 0; f < graph->numNodes(); ++f) {
      const Eigen::Vector3d& c = graph->positions[f];
      foreground[f] = c.x() > 6 && c.x() < 32 && c.y() > 4 && c.y() < 26;
    }
  }
};

/// For each stage heard in an uncancelled run, in order: a listener cancels the token when that
/// stage starts. segment() throws Cancelled, no stage after it starts, and the next segment()
/// of the same solver, with a fresh token, equals the uncancelled run.
void expectCancelledAtEveryStage(const Parameters& parameters) {
  const PlateauScene scene;
  const Prompt prompt = Prompt::ofForeground(scene.foreground);
  GrabCutSolver solver(scene.graph, parameters);
  std::vector<std::string> stages;
  solver.setStageListener([&](const std::string& stage) { stages.push_back(stage); });
  const SegmentationResult reference = solver.segment(prompt);
  const std::vector<std::string> reference_stages = stages;
  ASSERT_GT(reference.iterations, 1);
  ASSERT_GT(reference.object_nodes, 0);

  for (std::size_t at = 0; at < reference_stages.size(); ++at) {
    SCOPED_TRACE(::testing::Message()
                 << "cancelled at stage " << at << ", " << reference_stages[at]);
    const CancelToken token;
    solver.setCancelToken(token);
    solver.setStageListener(testing::cancellingAtStage(stages, token, at));
    EXPECT_THROW(solver.segment(prompt), Cancelled);
    EXPECT_EQ(stages, std::vector<std::string>(reference_stages.begin(),
                                               reference_stages.begin() + at + 1));

    solver.setCancelToken(CancelToken());
    solver.setStageListener(nullptr);
    const SegmentationResult again = solver.segment(prompt);
    EXPECT_EQ(again.labels, reference.labels);
    EXPECT_EQ(again.iterations, reference.iterations);
    EXPECT_EQ(again.energy, reference.energy);
  }
}

TEST(Cancellation, ACutCancelledAtAnyStageStopsThereAndTheNextCutIsUnaffected) {
  Parameters boykov_kolmogorov;
  boykov_kolmogorov.max_flow.ibfs_from_nodes = std::numeric_limits<int>::max();
  expectCancelledAtEveryStage(boykov_kolmogorov);
}

TEST(Cancellation, TheSameWithIbfs) {
  Parameters ibfs;
  ibfs.max_flow.ibfs_from_nodes = 0;
  expectCancelledAtEveryStage(ibfs);
}

TEST(Cancellation, TheSameWithHpf) {
  Parameters hpf;
  hpf.max_flow.hpf_from_nodes = 0;
  expectCancelledAtEveryStage(hpf);
}

TEST(Cancellation, ATokenSetBeforeSegmentStopsItAtItsFirstStage) {
  const PlateauScene scene;
  GrabCutSolver solver(scene.graph, Parameters());
  const CancelToken token;
  token.cancel();
  solver.setCancelToken(token);
  int stages_heard = 0;
  solver.setStageListener([&](const std::string&) { ++stages_heard; });
  EXPECT_THROW(solver.segment(Prompt::ofForeground(scene.foreground)), Cancelled);
  EXPECT_EQ(stages_heard, 1);
}

TEST(Cancellation, TheDataTermsSearchStopsOnASetToken) {
  const PlateauScene scene;
  const Parameters parameters;
  const EdgeWeights weights = computeEdgeWeights(*scene.graph, parameters, scene.foreground);
  const CancelToken token;
  token.cancel();
  EXPECT_THROW(computeDataTerm(*scene.graph, weights, scene.foreground, parameters, token),
               Cancelled);
  // A token never set changes nothing.
  const DataTerm plain = computeDataTerm(*scene.graph, weights, scene.foreground, parameters);
  const DataTerm with_token =
      computeDataTerm(*scene.graph, weights, scene.foreground, parameters, CancelToken());
  EXPECT_EQ(plain.path_distance, with_token.path_distance);
  EXPECT_EQ(plain.settle_order, with_token.settle_order);
}

TEST(Cancellation, TheFaceGraphBuilderStopsOnASetTokenAndLeavesTheReportAlone) {
  const MeshArrays mesh = testing::grid(30, 20);
  const CancelToken token;
  token.cancel();
  MeshTopologyReport report;
  report.components = -7;
  EXPECT_THROW(buildFaceGraph(mesh, &report, token), Cancelled);
  EXPECT_EQ(report.components, -7);
  EXPECT_EQ(buildFaceGraph(mesh, &report, CancelToken()).neighbors, buildFaceGraph(mesh).neighbors);
  EXPECT_EQ(report.components, 1);
}

}  // namespace
}  // namespace grabcut3d
