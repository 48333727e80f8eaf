#include "describe/plot.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "io/atomic_file.hpp"
#include "io/bgr_raster.hpp"
#include "io/input_error.hpp"
#include "io/png_codec.hpp"

namespace ccvfh::describe {

cv::Mat plotDescriptor(const std::vector<float>& values, const std::vector<DescriptorPart>& parts,
                       const std::string& title) {
  const int bar = values.size() > 700 ? 1 : 2, left = 20, right = 20, top = 50, plot_h = 260, bottom = 60;
  const int width = left + right + bar * static_cast<int>(values.size());
  cv::Mat img(top + plot_h + bottom, std::max(width, 400), CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar colors[] = {{200, 120, 40}, {40, 140, 220}, {60, 170, 60}, {40, 40, 200},
                               {170, 80, 170}, {120, 120, 40}, {30, 110, 160}, {90, 90, 90}};
  const int base = top + plot_h;
  cv::putText(img, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const auto& part = parts[p];
    const int x0 = left + bar * static_cast<int>(part.begin);
    const int x1 = left + bar * static_cast<int>(part.begin + part.size);
    if (p % 2 == 1) cv::rectangle(img, {x0, top}, {x1 - 1, base}, {242, 242, 242}, cv::FILLED);
    float peak = 0.0f;
    for (std::size_t i = part.begin; i < part.begin + part.size && i < values.size(); ++i)
      peak = std::max(peak, values[i]);
    for (std::size_t i = part.begin; i < part.begin + part.size && i < values.size(); ++i) {
      const int h = peak > 0.0f ? static_cast<int>(values[i] / peak * (plot_h - 10)) : 0;
      const int x = left + bar * static_cast<int>(i);
      if (h > 0) cv::rectangle(img, {x, base - h}, {x + bar - 1, base}, colors[p % 8], cv::FILLED);
    }
    cv::line(img, {x0, base}, {x0, base + 8}, {0, 0, 0});
    int baseline = 0;
    const cv::Size ts = cv::getTextSize(part.name, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline);
    const int tx = (x0 + x1) / 2 - ts.width / 2;
    cv::putText(img, part.name, {tx, base + 24 + static_cast<int>(p % 2) * 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colors[p % 8], 1,
                cv::LINE_AA);
  }
  cv::line(img, {left, base}, {left + bar * static_cast<int>(values.size()), base}, {0, 0, 0});
  cv::putText(img, "bin (each part scaled to its own maximum)", {left, base + 55}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
              {90, 90, 90}, 1, cv::LINE_AA);
  return img;
}

void writePlot(const std::filesystem::path& png, const cv::Mat& image) {
  io::writePng(png, io::rasterFromBgr(image));
}

}  // namespace ccvfh::describe
