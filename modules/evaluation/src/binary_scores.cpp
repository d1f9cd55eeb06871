#include "grabcut3d/evaluation/binary_scores.h"

#include <string>

#include "grabcut3d/algorithm/error.h"

namespace grabcut3d {

double BinaryScores::iou() const {
  const double union_size = true_positive + false_positive + false_negative;
  return union_size > 0 ? true_positive / union_size : 1.0;
}

double BinaryScores::precision() const {
  const double predicted = true_positive + false_positive;
  return predicted > 0 ? true_positive / predicted : 1.0;
}

double BinaryScores::recall() const {
  const double actual = true_positive + false_negative;
  return actual > 0 ? true_positive / actual : 1.0;
}

BinaryScores scoreBinary(const std::vector<std::uint8_t>& predicted,
                         const std::vector<std::uint8_t>& truth,
                         const std::vector<double>& weights) {
  if (predicted.size() != truth.size() || (!weights.empty() && weights.size() != truth.size())) {
    throw Error("scores: " + std::to_string(predicted.size()) + " predicted labels, " +
                std::to_string(truth.size()) + " true labels and " +
                std::to_string(weights.size()) + " weights do not match");
  }
  BinaryScores scores;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (predicted[i] && truth[i]) scores.true_positive += w;
    if (predicted[i] && !truth[i]) scores.false_positive += w;
    if (!predicted[i] && truth[i]) scores.false_negative += w;
    if (!predicted[i] && !truth[i]) scores.true_negative += w;
  }
  return scores;
}

}  // namespace grabcut3d
