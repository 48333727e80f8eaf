#pragma once
// The confusion matrix drawn with OpenCV, built into the drawing module; the tool calls
// drawConfusionMatrix (classification_report.hpp), which goes through the module.
#include <string>

#include <opencv2/core.hpp>

#include "evaluate/classification_metrics.hpp"

namespace ccvfh::evaluate {

cv::Mat renderConfusionMatrix(const ClassificationMetrics& m, const std::string& title);

}  // namespace ccvfh::evaluate
