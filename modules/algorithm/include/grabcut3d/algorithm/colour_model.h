#pragma once

#include <vector>

#include <Eigen/Core>

namespace grabcut3d {

/// A Gaussian mixture model of RGB colours (the colour models of 2D GrabCut, Rother et al.
/// 2004): p(c) = sum_k pi_k N(c; mu_k, Sigma_k). Colours are in [0, 1] per channel.
///
/// Fitting is deterministic (no random start): the components start from Orchard and Bouman's
/// binary split, the quantiser the GrabCut paper initialises with (the cluster of largest
/// principal variance is split at its mean across its principal axis until there are
/// `components` clusters or no cluster has any spread left), then a few rounds of hard
/// assignment (each sample to its most likely component, ties to the lower index) and refit,
/// as OpenCV's grabcut.cpp does once per iteration. Every covariance gets
/// kCovarianceFloor * I added, so that a cluster of identical colours (one sample, a uniformly
/// painted object, 8-bit quantisation) has a finite density.
class ColourModel {
 public:
  /// The regulariser added to every covariance's diagonal: a standard deviation of 0.01, about
  /// 2.5 levels of an 8-bit channel (a Kinect's colour noise is of that order).
  static constexpr double kCovarianceFloor = 1e-4;
  /// Rounds of hard assignment and refit after the split.
  static constexpr int kRefinementRounds = 3;

  struct Component {
    double weight = 0.0;  ///< pi_k, the components' weights sum to 1
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  ///< regularised
    Eigen::Matrix3d inverse = Eigen::Matrix3d::Identity();
    double log_normaliser = 0.0;  ///< log of N's constant: -(3 log 2 pi + log det Sigma) / 2
  };

  /// Fits at most `components` (1..16) Gaussians to the samples `colours[i]` with weight
  /// `weights[i]` (>= 0; 0 leaves the sample out; empty: every sample weighs 1). Throws
  /// grabcut3d::Error for a component count out of range, weights of another size than the
  /// colours, a negative or non-finite weight, a non-finite colour among the weighted samples,
  /// or no sample of positive weight.
  static ColourModel fit(const std::vector<Eigen::Vector3f>& colours,
                         const std::vector<double>& weights, int components);

  /// -log p(c), finite for every finite c.
  double negativeLogLikelihood(const Eigen::Vector3f& colour) const;

  const std::vector<Component>& components() const { return components_; }

 private:
  std::vector<Component> components_;
};

}  // namespace grabcut3d
