#include "segment/overlay.hpp"

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "io/bgr_raster.hpp"
#include "io/input_error.hpp"
#include "io/png_codec.hpp"

namespace ccvfh::segment {

cv::Mat renderOverlay(const io::Cloud& cloud, const Segmentation& seg, const std::vector<std::string>& captions) {
  return renderOverlay(cloud, seg, captions, {});
}

cv::Mat renderOverlay(const io::Cloud& cloud, const Segmentation& seg, const std::vector<std::string>& captions,
                      const std::vector<bool>& greyed) {
  const bool organised = cloud.isOrganized() && cloud.height > 1;
  const int w = organised ? static_cast<int>(cloud.width) : 640;
  const int h = organised ? static_cast<int>(cloud.height) : 480;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  std::vector<int> pixel(cloud.size(), -1);
  std::vector<float> zbuf(static_cast<std::size_t>(w) * h, INFINITY);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    int u, v;
    if (organised) {
      u = static_cast<int>(i % cloud.width);
      v = static_cast<int>(i / cloud.width);
    } else {
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) || p.z <= 0) continue;
      u = static_cast<int>(std::lround(570.3 * p.x / p.z + 320.0));
      v = static_cast<int>(std::lround(570.3 * p.y / p.z + 240.0));
      if (u < 0 || v < 0 || u >= w || v >= h) continue;
      if (p.z >= zbuf[v * w + u]) continue;  // nearest point wins the pixel
      zbuf[v * w + u] = p.z;
    }
    pixel[i] = v * w + u;
    img.at<cv::Vec3b>(v, u) = cv::Vec3b(p.b, p.g, p.r);
  }
  // Distinct hues by golden-ratio steps, so neighbouring ids do not look alike.
  for (std::size_t k = 0; k < seg.objects.size(); ++k) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<int>(std::fmod(k * 0.618034, 1.0) * 180), 255, 255));
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b tint = bgr.at<cv::Vec3b>(0, 0);
    const bool grey = k < greyed.size() && greyed[k];
    long su = 0, sv = 0, count = 0;
    for (int i : seg.objects[k].indices) {
      if (pixel[i] < 0) continue;
      const int u = pixel[i] % w, v = pixel[i] / w;
      cv::Vec3b& c = img.at<cv::Vec3b>(v, u);
      if (grey) {
        const int luma = (c[0] + c[1] + c[2]) / 3;
        c = cv::Vec3b::all(static_cast<unsigned char>(96 + luma / 3));
      } else {
        for (int ch = 0; ch < 3; ++ch) c[ch] = static_cast<unsigned char>((c[ch] + 2 * tint[ch]) / 3);
      }
      su += u; sv += v; ++count;
    }
    if (count == 0) continue;
    const cv::Point at(static_cast<int>(su / count) - 8, static_cast<int>(sv / count) + 8);
    const std::string text = k < captions.size() ? captions[k] : std::to_string(k + 1);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.8, grey ? cv::Scalar(170, 170, 170) : cv::Scalar(255, 255, 255),
                2, cv::LINE_AA);
  }
  return img;
}

void writeOverlay(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                  const std::vector<std::string>& captions, const std::vector<bool>& greyed) {
  io::writePng(png, io::rasterFromBgr(renderOverlay(cloud, seg, captions, greyed)));
}

void writeOverlay(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                  const std::vector<std::string>& captions) {
  writeOverlay(png, cloud, seg, captions, {});
}

}  // namespace ccvfh::segment
