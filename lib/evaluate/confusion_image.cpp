// The confusion matrix as an image (classification_report.hpp, drawConfusionMatrix); built into
// the drawing module (draw_module.hpp).
#include <string>

#include <opencv2/imgproc.hpp>

#include "evaluate/confusion_image.hpp"

namespace ccvfh::evaluate {

cv::Mat renderConfusionMatrix(const ClassificationMetrics& m, const std::string& title) {
  const int k = static_cast<int>(m.classes.size());
  const int cell = 56, left = 150, top = 150, font = cv::FONT_HERSHEY_SIMPLEX;
  cv::Mat img(top + k * cell + 20, left + k * cell + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {10, 24}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "rows: true, columns: predicted", {10, 46}, font, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  for (int r = 0; r < k; ++r) {
    std::size_t row_sum = 0;
    for (int c = 0; c < k; ++c) row_sum += m.confusion[r][c];
    for (int c = 0; c < k; ++c) {
      const double share = row_sum ? double(m.confusion[r][c]) / row_sum : 0.0;
      // White to dark blue by the share of the true class's rows: the diagonal reads as recall.
      const cv::Scalar colour(255 - 100 * share, 255 - 200 * share, 255 - 225 * share);
      const cv::Rect box(left + c * cell, top + r * cell, cell, cell);
      cv::rectangle(img, box, colour, cv::FILLED);
      cv::rectangle(img, box, cv::Scalar(180, 180, 180), 1);
      const std::string text = std::to_string(m.confusion[r][c]);
      int base = 0;
      const cv::Size ts = cv::getTextSize(text, font, 0.45, 1, &base);
      cv::putText(img, text, {box.x + (cell - ts.width) / 2, box.y + (cell + ts.height) / 2}, font, 0.45,
                  share > 0.5 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    cv::putText(img, m.classes[r].substr(0, 18), {6, top + r * cell + cell / 2 + 5}, font, 0.42, cv::Scalar(0, 0, 0),
                1, cv::LINE_AA);
  }
  // Column names rotated by drawing them into a strip and transposing it.
  for (int c = 0; c < k; ++c) {
    cv::Mat strip(cell, top - 60, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(strip, m.classes[c].substr(0, 14), {4, cell / 2 + 5}, font, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::Mat rotated;
    cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    rotated.copyTo(img(cv::Rect(left + c * cell, 58, cell, top - 60)));
  }
  return img;
}

}  // namespace ccvfh::evaluate
