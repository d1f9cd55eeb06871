#include <cmath>

#include <pcl/segmentation/grabcut_segmentation.h>

#include "methods.h"

namespace grabcut3d::eval {
namespace {

// PCL 1.13's GrabCut with access to its hard segmentation, a cap on the refinements and, on
// request, the textbook beta: computeBetaOrganized() stores the colour distances in the
// neighbour links and sets beta_ = 1e5 / (2 <d>); we recompute them, divide beta by 1e5 and
// rebuild the link weights before the GMMs are first fitted.
class CappedGrabCut : public pcl::GrabCut<pcl::PointXYZRGBA> {
 public:
  explicit CappedGrabCut(bool textbook_beta) : textbook_beta_(textbook_beta) {}

  std::vector<std::uint8_t> run(int max_iterations) {
    for (int i = 0; i < max_iterations; ++i)
      if (refineOnce() == 0) break;
    std::vector<std::uint8_t> mask(hard_segmentation_.size());
    for (std::size_t k = 0; k < mask.size(); ++k)
      mask[k] = hard_segmentation_[k] == pcl::segmentation::grabcut::SegmentationForeground;
    return mask;
  }
  float beta() const { return beta_; }

 protected:
  void fitGMMs() override {
    if (textbook_beta_ && image_->isOrganized()) {
      computeBetaOrganized();
      beta_ *= 1e-5f;
      computeNLinksOrganized();
    }
    pcl::GrabCut<pcl::PointXYZRGBA>::fitGMMs();
  }

 private:
  bool textbook_beta_;
};

}  // namespace

Method pclGrabCut(const GrabCutOptions& options) {
  return [options](const Scene& scene, const std::vector<BoxPrompt>& boxes) {
    Prediction prediction;
    if (!scene.organized || boxes.size() != 1) return prediction;
    const PixelRect& r = boxes.front().rect;
    const int width = static_cast<int>(scene.organized->width);
    auto inside = std::make_shared<pcl::PointIndices>();
    for (int v = int(std::ceil(r.v_min)); v <= int(std::floor(r.v_max)); ++v)
      for (int u = int(std::ceil(r.u_min)); u <= int(std::floor(r.u_max)); ++u)
        inside->indices.push_back(v * width + u);
    CappedGrabCut grabcut(options.textbook_beta);
    grabcut.setInputCloud(scene.organized);
    grabcut.setBackgroundPointsIndices(inside);
    prediction.points = grabcut.run(options.max_iterations);
    for (std::size_t i = 0; i < prediction.points.size(); ++i)
      prediction.points[i] = prediction.points[i] && scene.valid_points[i];
    return prediction;
  };
}

}  // namespace grabcut3d::eval
