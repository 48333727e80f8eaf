#include "evaluate/draw_module.hpp"

#include "evaluate/classification_report.hpp"
#include "evaluate/grasp_overlay.hpp"
#include "io/optional_module.hpp"

namespace ccvfh::evaluate {

const EvaluateDrawModule& evaluateDrawModule() {
  return io::moduleTable<EvaluateDrawModule>(kEvaluateDrawModule, kEvaluateDrawEntry, [](const EvaluateDrawModule& m) {
    return m.metrics_size == sizeof(ClassificationMetrics) && m.confusion && m.grasps && m.overlay;
  });
}

cv::Mat drawConfusionMatrix(const ClassificationMetrics& m, const std::string& title) {
  return evaluateDrawModule().confusion(m, title);
}

int drawGrasps(cv::Mat& bgr, const nlohmann::json& plan, const std::string& plan_name, const std::string& input_path,
               const io::CameraIntrinsics& camera) {
  return evaluateDrawModule().grasps(bgr, plan, plan_name, input_path, camera);
}

cv::Mat drawSegmentOverlay(const io::Cloud& cloud, const segment::Segmentation& seg,
                           const std::vector<std::string>& captions, const std::vector<bool>& greyed) {
  return evaluateDrawModule().overlay(cloud, seg, captions, greyed);
}

}  // namespace ccvfh::evaluate
