// The graph cut and the refinement loop: on small graphs the solver's labelling has the least
// energy of all 2^n labellings; the loop stops when the labels settle or at the cap.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <utility>

#include "grabcut3d/algorithm/data_term.h"
#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/algorithm/segmentation.h"
#include "random_graphs.h"
#include "test_meshes.h"

namespace grabcut3d {
namespace {

void expectMinimumEnergy(double hard_background_cost) {
  std::mt19937 random(5);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 3 + trial % 14;  // up to 16 nodes
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(n, 3.0, random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(n, 0.75, random);
    Parameters parameters;
    parameters.max_iterations = 1;
    parameters.energy.hard_background_cost = hard_background_cost;
    parameters.component_filter.enabled = false;    // the bare minimum cut
    parameters.energy.gamma = 0.5 + trial % 5;      // vary the balance so both terms matter
    parameters.energy.gamma_reference_faces = 0.0;  // this gamma, which the brute force uses
    const GrabCutSolver solver(graph, parameters);
    const SegmentationResult result = solver.segment(Prompt::ofForeground(foreground));
    const DataTerm data = computeDataTerm(*graph, result.weights, foreground, parameters);
    const double best =
        testing::bruteForceMinimumEnergy(*graph, result.weights, data, foreground, parameters);
    EXPECT_NEAR(result.energy, best, 1e-9 * (1 + best)) << "trial " << trial;
    EXPECT_EQ(result.iterations, 1);
  }
}

TEST(Segmentation, OneCutHasTheMinimumEnergyWithHardBackground) {
  expectMinimumEnergy(std::numeric_limits<double>::infinity());
}

TEST(Segmentation, OneCutHasTheMinimumEnergyWithFiniteK) {
  expectMinimumEnergy(3.0);
}

TEST(Segmentation, HardBackgroundNeverBecomesObject) {
  std::mt19937 random(9);
  for (int trial = 0; trial < 50; ++trial) {
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(60, 3.0, random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(60, 0.5, random);
    const SegmentationResult result =
        GrabCutSolver(graph, Parameters{}).segment(Prompt::ofForeground(foreground));
    for (int i = 0; i < 60; ++i) {
      if (!foreground[i]) EXPECT_EQ(result.labels[i], 0);
    }
  }
}

TEST(Segmentation, RefinementStopsWhenLabelsSettleOrAtTheCap) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 30; ++trial) {
    auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(200, 3.0, random));
    const std::vector<std::uint8_t> foreground = testing::randomMask(200, 0.8, random);
    Parameters parameters;
    parameters.energy.gamma = 0.3;  // weak smoothness: the labels keep moving for a while
    parameters.max_iterations = 1 + trial % 4;
    const SegmentationResult result =
        GrabCutSolver(graph, parameters).segment(Prompt::ofForeground(foreground));
    EXPECT_LE(result.iterations, parameters.max_iterations);
    EXPECT_EQ(result.energy_per_iteration.size(), static_cast<std::size_t>(result.iterations));
    if (result.iterations < parameters.max_iterations) EXPECT_TRUE(result.converged);
    if (result.converged && result.iterations > 1) {
      // Settled: the last solve changed nothing, so one iteration fewer gives the same labels.
      Parameters fewer = parameters;
      fewer.max_iterations = result.iterations - 1;
      const SegmentationResult capped =
          GrabCutSolver(graph, fewer).segment(Prompt::ofForeground(foreground));
      EXPECT_FALSE(capped.converged);
      EXPECT_EQ(capped.labels, result.labels);
    }
    // Foreground only shrinks: F_{t+1} is a subset of F_t.
    for (int i = 0; i < 200; ++i) {
      if (result.labels[i]) EXPECT_TRUE(foreground[i]);
    }
  }
}

// A floor with a raised block, built as a 16 x 16 grid whose central 4 x 4 squares are lifted
// into a plateau, and the box around it: the faces with centroids in x, y 3..13.
struct PlateauScene {
  std::shared_ptr<SurfaceGraph> graph;
  std::vector<std::uint8_t> box;
};

PlateauScene plateauScene() {
  MeshArrays mesh = testing::grid(16, 16);
  for (auto& p : mesh.points) {
    if (p.x() >= 6 && p.x() <= 10 && p.y() >= 6 && p.y() <= 10) p.z() = 3.0f;
  }
  PlateauScene scene{std::make_shared<SurfaceGraph>(buildFaceGraph(mesh)), {}};
  scene.box.assign(scene.graph->numNodes(), 0);
  for (std::int32_t f = 0; f < scene.graph->numNodes(); ++f) {
    const Eigen::Vector3d& c = scene.graph->positions[f];
    scene.box[f] = c.x() > 3 && c.x() < 13 && c.y() > 3 && c.y() < 13;
  }
  return scene;
}

TEST(Segmentation, CutFollowsTheConcaveCrease) {
  // The faces of the block are the object, the floor inside the box is not.
  const PlateauScene scene = plateauScene();
  const auto& graph = scene.graph;
  std::vector<std::uint8_t> truth(graph->numNodes(), 0);
  for (std::int32_t f = 0; f < graph->numNodes(); ++f)
    truth[f] = graph->positions[f].z() > 0.5;  // the plateau and its walls, up to the crease
  const SegmentationResult result =
      GrabCutSolver(graph, Parameters{}).segment(Prompt::ofForeground(scene.box));
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.labels, truth);
}

TEST(Segmentation, ABoxThatFramesOneObjectAndCutsANeighbourKeepsTheFramedOne) {
  // A block (x 6-10, y 3-7) framed by the box, and a ridge (y 10-12) that runs across the
  // whole floor, so the box cuts it: inside the box the ridge is a bigger surface than the block,
  // but it goes on outside, where it is background.
  MeshArrays mesh = testing::grid(16, 16);
  for (auto& p : mesh.points) {
    if (p.x() >= 6 && p.x() <= 10 && p.y() >= 3 && p.y() <= 7) p.z() = 3.0f;
    if (p.y() >= 10 && p.y() <= 12) p.z() = 3.0f;
  }
  auto graph = std::make_shared<SurfaceGraph>(buildFaceGraph(mesh));
  std::vector<std::uint8_t> box(graph->numNodes(), 0), block(graph->numNodes(), 0),
      ridge(graph->numNodes(), 0);
  std::int64_t ridge_in_box = 0, block_faces = 0;
  for (std::int32_t f = 0; f < graph->numNodes(); ++f) {
    const Eigen::Vector3d& c = graph->positions[f];
    box[f] = c.x() > 2 && c.x() < 14 && c.y() > 1.5 && c.y() < 12.5;
    block[f] = c.z() > 0.5 && c.y() < 8.5;
    ridge[f] = c.z() > 0.5 && c.y() > 8.5;
    ridge_in_box += ridge[f] && box[f], block_faces += block[f];
  }
  ASSERT_GT(ridge_in_box, block_faces);  // by area alone, the ridge would win
  const SegmentationResult result =
      GrabCutSolver(graph, Parameters{}).segment(Prompt::ofForeground(box));
  EXPECT_GE(testing::maskIou(result.labels, block), 0.95);
  for (std::int32_t f = 0; f < graph->numNodes(); ++f)
    if (ridge[f]) EXPECT_FALSE(result.labels[f]) << "ridge face " << f;
}

TEST(Segmentation, IsDeterministic) {
  std::mt19937 random(21);
  auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(500, 3.0, random));
  const std::vector<std::uint8_t> foreground = testing::randomMask(500, 0.6, random);
  Parameters parameters;
  parameters.energy.gamma = 1.0;
  const SegmentationResult a =
      GrabCutSolver(graph, parameters).segment(Prompt::ofForeground(foreground));
  const SegmentationResult b =
      GrabCutSolver(graph, parameters).segment(Prompt::ofForeground(foreground));
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.iterations, b.iterations);
}

// The max-flow solver is a matter of time only: IBFS, HPF and BK, each for every network, give
// the same labels, iterations and energies through the whole refinement (grids with a plateau,
// so the cut has long ties-free boundaries; random graphs with hard background).
TEST(Segmentation, IbfsHpfAndBoykovKolmogorovGiveTheSameSegmentation) {
  Parameters bk, ibfs, hpf;
  bk.max_flow.ibfs_from_nodes = std::numeric_limits<int>::max();  // never IBFS
  bk.max_flow.hpf_from_nodes = std::numeric_limits<int>::max();   // never HPF
  ibfs.max_flow.ibfs_from_nodes = 0;                              // always IBFS
  ibfs.max_flow.hpf_from_nodes = std::numeric_limits<int>::max();
  hpf.max_flow.hpf_from_nodes = 0;  // always HPF
  std::mt19937 random(8);
  for (int trial = 0; trial < 12; ++trial) {
    std::shared_ptr<SurfaceGraph> graph;
    std::vector<std::uint8_t> foreground;
    if (trial % 2 == 0) {
      MeshArrays mesh = testing::grid(24 + trial, 20);
      for (auto& p : mesh.points) {
        if (p.x() >= 8 && p.x() <= 14 && p.y() >= 6 && p.y() <= 12 + trial % 3) p.z() = 3.0f;
      }
      graph = std::make_shared<SurfaceGraph>(buildFaceGraph(mesh));
      foreground.assign(graph->numNodes(), 0);
      for (std::int32_t f = 0; f < graph->numNodes(); ++f) {
        const Eigen::Vector3d& c = graph->positions[f];
        foreground[f] = c.x() > 3 && c.x() < 20 && c.y() > 2 && c.y() < 17;
      }
    } else {
      graph = std::make_shared<SurfaceGraph>(testing::randomGraph(400, 3.0, random));
      foreground = testing::randomMask(400, 0.7, random);
      bk.energy.gamma = ibfs.energy.gamma = hpf.energy.gamma = 0.5 + trial % 3;
    }
    const SegmentationResult a = GrabCutSolver(graph, bk).segment(Prompt::ofForeground(foreground));
    const SegmentationResult b =
        GrabCutSolver(graph, ibfs).segment(Prompt::ofForeground(foreground));
    const SegmentationResult c =
        GrabCutSolver(graph, hpf).segment(Prompt::ofForeground(foreground));
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    for (const SegmentationResult* other : {&b, &c}) {
      EXPECT_EQ(a.labels, other->labels);
      EXPECT_EQ(a.iterations, other->iterations);
      ASSERT_EQ(a.energy_per_iteration.size(), other->energy_per_iteration.size());
      for (std::size_t k = 0; k < a.energy_per_iteration.size(); ++k)
        EXPECT_NEAR(a.energy_per_iteration[k], other->energy_per_iteration[k],
                    1e-9 * (1 + std::abs(a.energy_per_iteration[k])));
    }
  }
}

// gamma against the box's size: the data term sums over the faces of F and the smoothness over
// the links of the cut, so a surface sampled k times finer (k^2 faces, k links across) needs k
// times gamma for the same cut: gamma scales with the square root of F's faces.
TEST(Segmentation, GammaScalesWithTheSquareRootOfTheFacesInTheBox) {
  Parameters::Energy energy;
  EXPECT_EQ(energy.gamma_reference_faces, 20000.0);  // the default
  EXPECT_DOUBLE_EQ(effectiveGamma(energy, 20000), 150.0);
  EXPECT_DOUBLE_EQ(effectiveGamma(energy, 80000), 300.0);
  EXPECT_DOUBLE_EQ(effectiveGamma(energy, 5000), 75.0);
  EXPECT_EQ(effectiveGamma(energy, 0), energy.gamma);
  energy.gamma_reference_faces = 0.0;  // the paper's: one gamma for every box
  EXPECT_EQ(effectiveGamma(energy, 5000), energy.gamma);
  // The solver cuts with it and says so: the same energy as the fixed gamma it comes to.
  const PlateauScene scene = plateauScene();
  const auto& graph = scene.graph;
  const std::vector<std::uint8_t>& box = scene.box;
  Parameters scaled;
  scaled.energy.gamma_reference_faces = 1000.0;
  const SegmentationResult by_size =
      GrabCutSolver(graph, scaled).segment(Prompt::ofForeground(box));
  const double expected = effectiveGamma(scaled.energy, by_size.initial_foreground);
  EXPECT_DOUBLE_EQ(by_size.gamma, expected);
  EXPECT_LT(by_size.gamma, 150.0);  // fewer faces than the reference
  Parameters paper;
  paper.energy.gamma_reference_faces = 0.0;
  Parameters fixed = paper;
  fixed.energy.gamma = expected;
  const SegmentationResult by_hand = GrabCutSolver(graph, fixed).segment(Prompt::ofForeground(box));
  EXPECT_EQ(by_size.labels, by_hand.labels);
  EXPECT_DOUBLE_EQ(by_size.energy, by_hand.energy);
  EXPECT_EQ(GrabCutSolver(graph, paper).segment(Prompt::ofForeground(box)).gamma, 150.0);
}

TEST(Segmentation, InvalidParametersAreNamed) {
  std::mt19937 random(5);
  auto graph = std::make_shared<SurfaceGraph>(testing::randomGraph(20, 3.0, random));
  const std::pair<const char*, void (*)(Parameters&)> bad[] = {
      {"energy.sigma_u", [](Parameters& p) { p.energy.sigma_u = 0.0; }},
      {"energy.filtered_sigma_u_factor",
       [](Parameters& p) { p.energy.filtered_sigma_u_factor = -1.0; }},
      {"energy.filtered_sigma_u_factor",
       [](Parameters& p) {
         p.energy.filtered_sigma_u_factor = std::numeric_limits<double>::infinity();
       }},
      {"normal_filter.iterations", [](Parameters& p) { p.normal_filter.iterations = -1; }},
      {"box_edge.min_span", [](Parameters& p) { p.box_edge.min_span = 0.0; }},
      {"max_flow.hpf_from_nodes", [](Parameters& p) { p.max_flow.hpf_from_nodes = -1; }},
      {"max_flow.ibfs_from_nodes", [](Parameters& p) { p.max_flow.ibfs_from_nodes = -1; }},
      {"energy.gamma_reference_faces",
       [](Parameters& p) { p.energy.gamma_reference_faces = -1.0; }},
      {"frustum.hidden_reach", [](Parameters& p) { p.frustum.hidden_reach = -1.0; }},
      {"max_iterations", [](Parameters& p) { p.max_iterations = 0; }}};
  for (const auto& [name, spoil] : bad) {
    Parameters parameters;
    spoil(parameters);
    try {
      GrabCutSolver solver(graph, parameters);
      ADD_FAILURE() << name << ": accepted";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find(std::string("parameter ") + name), std::string::npos)
          << error.what();
    }
  }
  EXPECT_NO_THROW(GrabCutSolver(graph, Parameters{}));
}

}  // namespace
}  // namespace grabcut3d
