// The one exported function of libccvfh_evaluate_draw.so (draw_module.hpp says why it exists).
#include "evaluate/draw_module.hpp"
#include "segment/overlay.hpp"

namespace {
cv::Mat overlay(const ccvfh::io::Cloud& cloud, const ccvfh::segment::Segmentation& seg,
                const std::vector<std::string>& captions, const std::vector<bool>& greyed) {
  return ccvfh::segment::renderOverlay(cloud, seg, captions, greyed);
}
}  // namespace

extern "C" __attribute__((visibility("default"))) const ccvfh::evaluate::EvaluateDrawModule*
ccvfh_evaluate_draw_module() {
  static const ccvfh::evaluate::EvaluateDrawModule m{sizeof(ccvfh::evaluate::ClassificationMetrics),
                                                     &ccvfh::evaluate::renderConfusionMatrix,
                                                     &ccvfh::evaluate::renderGrasps, &overlay};
  return &m;
}
