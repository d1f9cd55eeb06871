// The colour term: its costs, the cut it gives (the least energy with the term), and the
// extraction of a patch that differs from its surroundings only in colour, through the solver
// and through GrabCut3DMesh with a coloured PCL mesh.

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "flat_scene.h"
#include "grabcut3d/algorithm/colour_term.h"
#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "random_graphs.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

using namespace testing;

TEST(ColourTerm, CostsLieInZeroToTheWeightAndFavourTheMatchingModel) {
  const FlatScene scene = flatScene();
  const SurfaceGraph& graph = *scene.graph;
  Parameters parameters;
  parameters.colour.weight = 3.0;
  // F = the red patch; the rest's samples = F and its one-ring: green.
  const std::vector<std::uint8_t> region = colourSampleRegion(graph, scene.red);
  const ColourTerm term = computeColourTerm(graph, scene.red, region, parameters);
  ASSERT_TRUE(term.active());
  int ring = 0;
  for (std::int32_t i = 0; i < graph.numNodes(); ++i) {
    ring += region[i] && !scene.red[i];
    if (!scene.red[i]) {
      EXPECT_EQ(term.object_cost[i], 0.0);
      EXPECT_EQ(term.background_cost[i], 0.0);
      continue;
    }
    EXPECT_GE(term.object_cost[i], 0.0);
    EXPECT_GE(term.background_cost[i], 0.0);
    EXPECT_NEAR(term.object_cost[i] + term.background_cost[i], 3.0, 1e-12);
    EXPECT_GT(term.excess(i), 2.9);  // red is the object's colour, not the rest's
  }
  EXPECT_GT(ring, 0);
  // Inactive: no weight, no colours, no rest to sample.
  parameters.colour.weight = 0.0;
  EXPECT_FALSE(computeColourTerm(graph, scene.red, region, parameters).active());
  parameters.colour.weight = 3.0;
  SurfaceGraph colourless = graph;
  colourless.colours.clear();
  EXPECT_FALSE(computeColourTerm(colourless, scene.red, region, parameters).active());
  EXPECT_FALSE(computeColourTerm(graph, scene.red, scene.red, parameters).active());
  SurfaceGraph short_colours = graph;
  short_colours.colours.pop_back();
  EXPECT_THROW(computeColourTerm(short_colours, scene.red, region, parameters), Error);
}

TEST(ColourTerm, ParametersOutOfRangeAreNamed) {
  auto message = [](const Parameters& p) {
    try {
      validateParameters(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Parameters p;
  EXPECT_EQ(message(p), "");
  for (double bad :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    p.colour.weight = bad;
    EXPECT_NE(message(p).find("colour.weight"), std::string::npos) << bad;
  }
  p.colour.weight = 2.0;
  EXPECT_EQ(message(p), "");
  for (int bad : {0, 17}) {
    p.colour.components = bad;
    EXPECT_NE(message(p).find("colour.components"), std::string::npos) << bad;
  }
  p.colour.components = 16;
  EXPECT_EQ(message(p), "");
  p.colour.weight = -1.0;
  EXPECT_THROW(GrabCutSolver(flatScene().graph, p), Error);
}

// With the term, one cut still has the least energy of all labellings (the term included).
TEST(ColourTerm, OneCutHasTheMinimumEnergyWithTheTerm) {
  std::mt19937 random(17);
  std::uniform_real_distribution<float> channel(0.0f, 1.0f);
  int active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 4 + trial % 12;  // up to 15 nodes
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(n, 3.0, random));
    for (int i = 0; i < n; ++i)
      graph->colours.emplace_back(channel(random), channel(random), channel(random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(n, 0.6, random);
    Parameters parameters;
    parameters.max_iterations = 1;
    parameters.component_filter.enabled = false;
    parameters.energy.gamma = 0.5 + trial % 3;
    parameters.energy.gamma_reference_faces = 0.0;  // this gamma, which the brute force uses
    parameters.colour.weight = 0.5 + trial % 4;
    parameters.colour.components = 1 + trial % 3;
    const SegmentationResult result =
        GrabCutSolver(graph, parameters).segment(Prompt::ofForeground(foreground));
    const DataTerm data = computeDataTerm(*graph, result.weights, foreground, parameters);
    const ColourTerm colour =
        computeColourTerm(*graph, foreground, colourSampleRegion(*graph, foreground), parameters);
    EXPECT_EQ(result.colour_active, colour.active());
    active += colour.active();
    double best = std::numeric_limits<double>::infinity();
    std::vector<std::uint8_t> labels(n);
    for (std::uint32_t code = 0; code < (1u << n); ++code) {
      for (int i = 0; i < n; ++i) labels[i] = (code >> i) & 1u;
      best = std::min(best, segmentationEnergy(*graph, result.weights, data, foreground, labels,
                                               parameters, colour));
    }
    EXPECT_NEAR(result.energy, best, 1e-9 * (1 + best)) << "trial " << trial;
  }
  EXPECT_GT(active, 30);
}

TEST(ColourTerm, TheRedPatchIsChosenWithTheTermAndNotWithout) {
  const FlatScene scene = flatScene();
  const SegmentationResult off = GrabCutSolver(scene.graph, flatSceneParameters(0.0))
                                     .segment(Prompt::ofForeground(scene.foreground));
  const SegmentationResult on = GrabCutSolver(scene.graph, flatSceneParameters(10.0))
                                    .segment(Prompt::ofForeground(scene.foreground));
  EXPECT_FALSE(off.colour_active);
  EXPECT_TRUE(on.colour_active);
  const double iou_off = testing::maskIou(off.labels, scene.red);
  const double iou_on = testing::maskIou(on.labels, scene.red);
  EXPECT_LT(iou_off, 0.5);
  EXPECT_GT(iou_on, 0.95);
  // Deterministic.
  const SegmentationResult again = GrabCutSolver(scene.graph, flatSceneParameters(10.0))
                                       .segment(Prompt::ofForeground(scene.foreground));
  EXPECT_EQ(again.labels, on.labels);
  EXPECT_EQ(again.energy, on.energy);
  // A graph without colours ignores the weight.
  auto colourless = std::make_shared<SurfaceGraph>(*scene.graph);
  colourless->colours.clear();
  const SegmentationResult ignored = GrabCutSolver(colourless, flatSceneParameters(10.0))
                                         .segment(Prompt::ofForeground(scene.foreground));
  EXPECT_FALSE(ignored.colour_active);
  EXPECT_EQ(ignored.labels, off.labels);
  EXPECT_EQ(ignored.energy, off.energy);
}

}  // namespace
}  // namespace grabcut3d
