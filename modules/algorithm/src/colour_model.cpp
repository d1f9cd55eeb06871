#include "grabcut3d/algorithm/colour_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

namespace {

constexpr int kMaxComponents = 16;
/// A cluster whose principal variance is below this has no spread left to split.
constexpr double kNoSpread = 1e-12;

/// Weighted mean and scatter of the samples assigned to one cluster (two passes: the scatter
/// about the mean, not E[cc^T] - mu mu^T, which cancels badly for near-identical colours).
struct ClusterStats {
  double weight = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< unregularised
};

std::vector<ClusterStats> clusterStats(const std::vector<Eigen::Vector3d>& samples,
                                       const std::vector<double>& weights,
                                       const std::vector<int>& cluster, int num_clusters) {
  std::vector<ClusterStats> stats(num_clusters);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    stats[cluster[i]].weight += weights[i];
    stats[cluster[i]].mean += weights[i] * samples[i];
  }
  for (ClusterStats& s : stats)
    if (s.weight > 0.0) s.mean /= s.weight;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d d = samples[i] - stats[cluster[i]].mean;
    stats[cluster[i]].covariance += weights[i] * d * d.transpose();
  }
  for (ClusterStats& s : stats)
    if (s.weight > 0.0) s.covariance /= s.weight;
  return stats;
}

double logDensity(const ColourModel::Component& c, const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = x - c.mean;
  return std::log(c.weight) + c.log_normaliser - 0.5 * d.dot(c.inverse * d);
}

}  // namespace

ColourModel ColourModel::fit(const std::vector<Eigen::Vector3f>& colours,
                             const std::vector<double>& weights, int components) {
  if (components < 1 || components > kMaxComponents)
    throw Error("colour model: " + std::to_string(components) + " components; expected 1 to " +
                std::to_string(kMaxComponents));
  if (!weights.empty() && weights.size() != colours.size())
    throw Error("colour model: " + std::to_string(weights.size()) + " weights for " +
                std::to_string(colours.size()) + " colours");
  // The samples of positive weight, in input order.
  std::vector<Eigen::Vector3d> samples;
  std::vector<double> sample_weight;
  double total = 0.0;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (!(w >= 0.0) || !std::isfinite(w))
      throw Error("colour model: sample " + std::to_string(i) + " has weight " + std::to_string(w) +
                  "; expected a finite value >= 0");
    if (w == 0.0) continue;
    if (!colours[i].allFinite())
      throw Error("colour model: sample " + std::to_string(i) + " has a non-finite colour");
    samples.push_back(colours[i].cast<double>());
    sample_weight.push_back(w);
    total += w;
  }
  if (samples.empty() || !(total > 0.0))
    throw Error("colour model: no sample of positive weight to fit");

  // Orchard-Bouman: split the cluster of largest principal variance across its principal axis.
  std::vector<int> cluster(samples.size(), 0);
  int num_clusters = 1;
  std::vector<std::uint8_t> splittable(1, 1);
  while (num_clusters < components) {
    const std::vector<ClusterStats> stats =
        clusterStats(samples, sample_weight, cluster, num_clusters);
    int widest = -1;
    double widest_variance = kNoSpread;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    for (int k = 0; k < num_clusters; ++k) {
      if (!splittable[k] || stats[k].weight <= 0.0) continue;
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(stats[k].covariance);
      const double variance = eigen.eigenvalues()(2);  // ascending: the largest is last
      if (variance > widest_variance) {
        widest = k, widest_variance = variance;
        axis = eigen.eigenvectors().col(2);
      }
    }
    if (widest < 0) break;
    const double cut = axis.dot(stats[widest].mean);
    double moved = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (cluster[i] == widest && axis.dot(samples[i]) > cut) {
        cluster[i] = num_clusters;
        moved += sample_weight[i];
      }
    }
    if (moved <= 0.0 || moved >= stats[widest].weight) {
      // Rounding left one side empty: put the samples back and never try this cluster again.
      for (int& c : cluster)
        if (c == num_clusters) c = widest;
      splittable[widest] = 0;
      continue;
    }
    splittable.push_back(1);
    ++num_clusters;
  }

  ColourModel model;
  for (int round = 0;; ++round) {
    const std::vector<ClusterStats> stats =
        clusterStats(samples, sample_weight, cluster, num_clusters);
    model.components_.clear();
    for (const ClusterStats& s : stats) {
      if (s.weight <= 0.0) continue;  // emptied by the reassignment
      Component c;
      c.weight = s.weight / total;
      c.mean = s.mean;
      c.covariance = s.covariance + kCovarianceFloor * Eigen::Matrix3d::Identity();
      c.inverse = c.covariance.inverse();
      c.log_normaliser = -0.5 * (3.0 * std::log(2.0 * M_PI) + std::log(c.covariance.determinant()));
      model.components_.push_back(c);
    }
    if (round == kRefinementRounds) break;
    num_clusters = static_cast<int>(model.components_.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      int best = 0;
      double best_log = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < num_clusters; ++k) {
        const double l = logDensity(model.components_[k], samples[i]);
        if (l > best_log) best = k, best_log = l;
      }
      cluster[i] = best;
    }
  }
  return model;
}

double ColourModel::negativeLogLikelihood(const Eigen::Vector3f& colour) const {
  const Eigen::Vector3d x = colour.cast<double>();
  double largest = -std::numeric_limits<double>::infinity();
  double logs[kMaxComponents];
  for (std::size_t k = 0; k < components_.size(); ++k) {
    logs[k] = logDensity(components_[k], x);
    largest = std::max(largest, logs[k]);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < components_.size(); ++k) sum += std::exp(logs[k] - largest);
  return -(largest + std::log(sum));
}

}  // namespace grabcut3d
