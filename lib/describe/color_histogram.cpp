#include "describe/color_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace ccvfh::describe {
namespace {

// OpenCV's RGB2HSV_b (modules/imgproc/src/color_hsv.simd.hpp) works in 12-bit fixed point with
// two division tables rounded from double; the same tables give the same bytes.
constexpr int kShift = 12;

struct DivisionTables {
  std::array<int, 256> sat{}, hue{};
  DivisionTables() {
    for (int i = 1; i < 256; ++i) {
      sat[i] = static_cast<int>(std::lround((255 << kShift) / (1.0 * i)));
      hue[i] = static_cast<int>(std::lround((180 << kShift) / (6.0 * i)));
    }
  }
};

const DivisionTables& tables() {
  static const DivisionTables t;  // immutable after first use; C++11 guarantees thread-safe init
  return t;
}

}  // namespace

Hsv8 rgbToHsv8(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8) {
  const int r = r8, g = g8, b = b8;
  const int v = std::max(r, std::max(g, b));
  const int vmin = std::min(r, std::min(g, b));
  const int diff = v - vmin;
  const auto& t = tables();
  const int s = (diff * t.sat[v] + (1 << (kShift - 1))) >> kShift;
  int h;
  if (v == r) h = g - b;
  else if (v == g) h = b - r + 2 * diff;
  else h = r - g + 4 * diff;
  h = (h * t.hue[diff] + (1 << (kShift - 1))) >> kShift;
  if (h < 0) h += 180;
  Hsv8 out;
  out.h = static_cast<std::uint8_t>(h);
  out.s = static_cast<std::uint8_t>(s);
  out.v = static_cast<std::uint8_t>(v);
  return out;
}

namespace {
bool finitePoint(const pcl::PointXYZRGB& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

std::vector<float> colorHistogramValueNormalised(const io::Cloud& cloud) {
  std::vector<Hsv8> hsv;
  hsv.reserve(cloud.size());
  std::array<std::uint32_t, 256> v_count{};
  for (const auto& p : cloud.points) {
    if (!finitePoint(p)) continue;
    hsv.push_back(rgbToHsv8(p.r, p.g, p.b));
    ++v_count[hsv.back().v];
  }
  std::vector<float> out(kColorHistogramSize, 0.0f);
  if (hsv.empty()) return out;
  // The lower median: an exact integer, the same on every machine.
  std::size_t seen = 0, median = 0;
  while (median < 255 && (seen += v_count[median]) * 2 < hsv.size()) ++median;
  const double gain = median > 0 ? 128.0 / median : 1.0;
  std::array<std::uint32_t, kColorHistogramSize> counts{};
  for (const Hsv8& c : hsv) {
    const auto v = static_cast<std::uint8_t>(std::min(255L, std::lround(c.v * gain)));
    ++counts[hueBin(c.h)];
    ++counts[kHueBins + svBin(c.s)];
    ++counts[kHueBins + kSaturationBins + svBin(v)];
  }
  const double scale = 100.0 / hsv.size();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(counts[i] * scale);
  return out;
}

std::vector<float> colorHistogram(const io::Cloud& cloud) {
  std::array<std::uint32_t, kColorHistogramSize> counts{};
  std::uint32_t n = 0;
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Hsv8 hsv = rgbToHsv8(p.r, p.g, p.b);
    ++counts[hueBin(hsv.h)];
    ++counts[kHueBins + svBin(hsv.s)];
    ++counts[kHueBins + kSaturationBins + svBin(hsv.v)];
    ++n;
  }
  std::vector<float> out(kColorHistogramSize, 0.0f);
  if (n == 0) return out;
  // Every point lands once in each part, so each part sums to 100.
  const double scale = 100.0 / n;
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(counts[i] * scale);
  return out;
}

}  // namespace ccvfh::describe
