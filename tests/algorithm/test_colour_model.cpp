// The colour model: a deterministic Gaussian mixture of RGB colours fitted to weighted samples.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "grabcut3d/algorithm/colour_model.h"
#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {
namespace {

// `count` colours spread uniformly within +-spread of `centre` (a fixed generator).
std::vector<Eigen::Vector3f> cluster(const Eigen::Vector3f& centre, int count, float spread,
                                     std::mt19937& random) {
  std::uniform_real_distribution<float> offset(-spread, spread);
  std::vector<Eigen::Vector3f> colours;
  for (int i = 0; i < count; ++i)
    colours.push_back(centre + Eigen::Vector3f(offset(random), offset(random), offset(random)));
  return colours;
}

std::vector<Eigen::Vector3f> twoClusters() {
  std::mt19937 random(3);
  std::vector<Eigen::Vector3f> colours = cluster({0.9f, 0.1f, 0.1f}, 300, 0.05f, random);
  const std::vector<Eigen::Vector3f> blue = cluster({0.1f, 0.2f, 0.8f}, 100, 0.05f, random);
  colours.insert(colours.end(), blue.begin(), blue.end());
  return colours;
}

TEST(ColourModel, TwoClustersGiveTwoComponentsAtTheirCentres) {
  const ColourModel model = ColourModel::fit(twoClusters(), {}, 2);
  ASSERT_EQ(model.components().size(), 2u);
  const auto& c = model.components();
  const int red = c[0].mean.x() > c[1].mean.x() ? 0 : 1;
  EXPECT_LT((c[red].mean - Eigen::Vector3d(0.9, 0.1, 0.1)).norm(), 0.02);
  EXPECT_LT((c[1 - red].mean - Eigen::Vector3d(0.1, 0.2, 0.8)).norm(), 0.02);
  EXPECT_NEAR(c[red].weight, 0.75, 1e-12);
  EXPECT_NEAR(c[1 - red].weight, 0.25, 1e-12);
  // Uniform in +-0.05: variance 0.05^2 / 3 per channel, plus the floor.
  EXPECT_NEAR(c[red].covariance(0, 0), 0.05 * 0.05 / 3 + ColourModel::kCovarianceFloor, 3e-4);
}

TEST(ColourModel, LikelihoodIsHigherAtTheClustersThanAway) {
  const ColourModel model = ColourModel::fit(twoClusters(), {}, 5);
  EXPECT_LE(model.components().size(), 5u);
  const double at_red = model.negativeLogLikelihood({0.9f, 0.1f, 0.1f});
  const double at_blue = model.negativeLogLikelihood({0.1f, 0.2f, 0.8f});
  const double between = model.negativeLogLikelihood({0.5f, 0.15f, 0.45f});
  const double green = model.negativeLogLikelihood({0.1f, 0.9f, 0.1f});
  EXPECT_LT(at_red, between);
  EXPECT_LT(at_blue, between);
  EXPECT_LT(between, green);
  EXPECT_LT(at_red, at_blue);  // three times the samples
  EXPECT_TRUE(std::isfinite(green));
  EXPECT_TRUE(std::isfinite(model.negativeLogLikelihood({1e3f, -1e3f, 0.0f})));
}

TEST(ColourModel, FittingIsDeterministic) {
  const std::vector<Eigen::Vector3f> colours = twoClusters();
  const ColourModel a = ColourModel::fit(colours, {}, 5), b = ColourModel::fit(colours, {}, 5);
  ASSERT_EQ(a.components().size(), b.components().size());
  for (std::size_t k = 0; k < a.components().size(); ++k) {
    EXPECT_EQ(a.components()[k].weight, b.components()[k].weight);
    EXPECT_EQ(a.components()[k].mean, b.components()[k].mean);
    EXPECT_EQ(a.components()[k].covariance, b.components()[k].covariance);
  }
  for (const Eigen::Vector3f& c : colours)
    EXPECT_EQ(a.negativeLogLikelihood(c), b.negativeLogLikelihood(c));
}

TEST(ColourModel, WeightsCountAsRepeatedSamplesAndZeroLeavesASampleOut) {
  std::vector<Eigen::Vector3f> colours = twoClusters();
  std::vector<double> weights(colours.size(), 1.0);
  // Doubling every weight changes nothing; a zero-weight sample, even a NaN one, is ignored.
  std::vector<double> doubled(colours.size(), 2.0);
  colours.push_back({NAN, 0.0f, 0.0f});
  weights.push_back(0.0), doubled.push_back(0.0);
  const ColourModel a = ColourModel::fit(colours, weights, 3);
  const ColourModel b = ColourModel::fit(colours, doubled, 3);
  ASSERT_EQ(a.components().size(), b.components().size());
  for (std::size_t k = 0; k < a.components().size(); ++k) {
    EXPECT_NEAR(a.components()[k].weight, b.components()[k].weight, 1e-12);
    EXPECT_LT((a.components()[k].mean - b.components()[k].mean).norm(), 1e-12);
  }
  // A weight of 3 on one sample is that sample three times over.
  const std::vector<Eigen::Vector3f> few = {{0.2f, 0.2f, 0.2f}, {0.8f, 0.6f, 0.4f}};
  const ColourModel weighted = ColourModel::fit(few, {3.0, 1.0}, 1);
  const ColourModel repeated = ColourModel::fit({few[0], few[0], few[0], few[1]}, {}, 1);
  EXPECT_LT((weighted.components()[0].mean - repeated.components()[0].mean).norm(), 1e-12);
  EXPECT_LT((weighted.components()[0].covariance - repeated.components()[0].covariance).norm(),
            1e-12);
}

TEST(ColourModel, DegenerateSamplesGiveFiniteModels) {
  // All identical: no spread to split, one component, the floor as covariance.
  const std::vector<Eigen::Vector3f> same(500, Eigen::Vector3f(0.3f, 0.6f, 0.9f));
  const ColourModel flat = ColourModel::fit(same, {}, 5);
  ASSERT_EQ(flat.components().size(), 1u);
  EXPECT_LT((flat.components()[0].mean - Eigen::Vector3d(0.3, 0.6, 0.9)).norm(), 1e-6);
  EXPECT_NEAR(flat.components()[0].covariance(1, 1), ColourModel::kCovarianceFloor, 1e-12);
  EXPECT_TRUE(std::isfinite(flat.negativeLogLikelihood({0.3f, 0.6f, 0.9f})));
  EXPECT_TRUE(std::isfinite(flat.negativeLogLikelihood({0.0f, 0.0f, 0.0f})));
  EXPECT_LT(flat.negativeLogLikelihood({0.3f, 0.6f, 0.9f}),
            flat.negativeLogLikelihood({0.3f, 0.6f, 0.8f}));
  // One sample, and two distinct colours asked for five components.
  const ColourModel one = ColourModel::fit({{0.5f, 0.5f, 0.5f}}, {}, 5);
  ASSERT_EQ(one.components().size(), 1u);
  EXPECT_TRUE(std::isfinite(one.negativeLogLikelihood({0.5f, 0.5f, 0.5f})));
  std::vector<Eigen::Vector3f> two(10, Eigen::Vector3f(0.1f, 0.1f, 0.1f));
  two.resize(20, Eigen::Vector3f(0.9f, 0.9f, 0.9f));
  const ColourModel pair = ColourModel::fit(two, {}, 5);
  EXPECT_EQ(pair.components().size(), 2u);
  for (const auto& c : pair.components()) {
    EXPECT_NEAR(c.weight, 0.5, 1e-12);
    EXPECT_TRUE(std::isfinite(c.log_normaliser));
  }
  // Colours on a line (a singular covariance before the floor).
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 50; ++i) line.push_back(Eigen::Vector3f(1.0f, 1.0f, 1.0f) * (i / 49.0f));
  const ColourModel ramp = ColourModel::fit(line, {}, 5);
  for (const auto& c : ramp.components()) EXPECT_TRUE(std::isfinite(c.log_normaliser));
  EXPECT_TRUE(std::isfinite(ramp.negativeLogLikelihood({0.5f, 0.5f, 0.5f})));
}

TEST(ColourModel, BadInputIsAClearError) {
  const std::vector<Eigen::Vector3f> colours = {{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}};
  auto expectError = [](auto&& call, const std::string& part) {
    try {
      call();
      ADD_FAILURE() << "no error; expected one mentioning '" << part << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError([&] { ColourModel::fit({}, {}, 5); }, "no sample");
  expectError([&] { ColourModel::fit(colours, {0.0, 0.0}, 5); }, "no sample");
  expectError([&] { ColourModel::fit(colours, {1.0}, 5); }, "1 weights for 2 colours");
  expectError([&] { ColourModel::fit(colours, {1.0, -1.0}, 5); }, "sample 1 has weight");
  expectError([&] { ColourModel::fit(colours, {1.0, NAN}, 5); }, "sample 1 has weight");
  expectError([&] { ColourModel::fit({{0.1f, INFINITY, 0.0f}}, {}, 5); }, "non-finite colour");
  expectError([&] { ColourModel::fit(colours, {}, 0); }, "0 components");
  expectError([&] { ColourModel::fit(colours, {}, 17); }, "17 components");
}

}  // namespace
}  // namespace grabcut3d
