#pragma once
// ccvfh-eval draws (a confusion matrix when classify scores labelled rows, the frame and the
// grasps of `overlay`) with OpenCV's imgproc, whose libraries cost a few milliseconds of every start
// of the tool, a classify that draws nothing included. The drawing is built as the module
// libccvfh_evaluate_draw.so and loaded on first use (io/optional_module.hpp), as the segment
// overlay and the descriptor plot are.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "evaluate/classification_metrics.hpp"
#include "io/camera_intrinsics.hpp"
#include "segment/segmentation.hpp"

namespace ccvfh::evaluate {

struct EvaluateDrawModule {
  std::size_t metrics_size = 0;  // what the loader checks: a module of another build is refused
  cv::Mat (*confusion)(const ClassificationMetrics& m, const std::string& title) = nullptr;
  int (*grasps)(cv::Mat& bgr, const nlohmann::json& plan, const std::string& plan_name, const std::string& input_path,
                const io::CameraIntrinsics& camera) = nullptr;
  cv::Mat (*overlay)(const io::Cloud& cloud, const segment::Segmentation& seg, const std::vector<std::string>& captions,
                     const std::vector<bool>& greyed) = nullptr;  // segment::renderOverlay
};

inline constexpr const char* kEvaluateDrawModule = "libccvfh_evaluate_draw.so";
inline constexpr const char* kEvaluateDrawEntry = "ccvfh_evaluate_draw_module";

// The module's table, loaded on the first call; throws io::InputError when it cannot be.
const EvaluateDrawModule& evaluateDrawModule();

// segment::renderOverlay (segment/overlay.hpp) through the module: the frame with each object
// tinted and captioned.
cv::Mat drawSegmentOverlay(const io::Cloud& cloud, const segment::Segmentation& seg,
                           const std::vector<std::string>& captions, const std::vector<bool>& greyed);

// The module's own functions, behind drawConfusionMatrix (classification_report.hpp) and
// drawGrasps (grasp_overlay.hpp).
cv::Mat renderConfusionMatrix(const ClassificationMetrics& m, const std::string& title);
int renderGrasps(cv::Mat& bgr, const nlohmann::json& plan, const std::string& plan_name, const std::string& input_path,
                 const io::CameraIntrinsics& camera);

}  // namespace ccvfh::evaluate
