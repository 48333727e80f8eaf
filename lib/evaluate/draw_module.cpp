#include "evaluate/draw_module.hpp"

#include "evaluate/classification_report.hpp"
#include "io/optional_module.hpp"

namespace ccvfh::evaluate {

const EvaluateDrawModule& evaluateDrawModule() {
  return io::moduleTable<EvaluateDrawModule>(kEvaluateDrawModule, kEvaluateDrawEntry, [](const EvaluateDrawModule& m) {
    return m.metrics_size == sizeof(ClassificationMetrics) && m.confusion && m.overlay;
  });
}

io::RasterImage drawConfusionMatrix(const ClassificationMetrics& m, const std::string& title) {
  return evaluateDrawModule().confusion(m, title);
}

io::RasterImage drawSegmentOverlay(const io::Cloud& cloud, const segment::Segmentation& seg,
                                   const std::vector<std::string>& captions, const std::vector<bool>& greyed,
                                   GraspsToDraw* grasps) {
  return evaluateDrawModule().overlay(cloud, seg, captions, greyed, grasps);
}

}  // namespace ccvfh::evaluate
