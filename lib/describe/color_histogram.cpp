#include "describe/color_histogram.hpp"

#include <algorithm>
#include <cmath>

#include "io/finite_point.hpp"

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

std::vector<Hsv8> finiteHsv(const io::Cloud& cloud) {
  std::vector<Hsv8> hsv;
  hsv.reserve(cloud.size());
  for (const auto& p : cloud.points)
    if (io::finitePoint(p)) hsv.push_back(rgbToHsv8(p.r, p.g, p.b));
  return hsv;
}

// The three parts of the histogram, V scaled by `value_gain` first (1: as measured). Every point
// lands once in each part, so each part sums to 100.
std::vector<float> binned(const std::vector<Hsv8>& hsv, double value_gain) {
  std::vector<float> out(kColorHistogramSize, 0.0f);
  if (hsv.empty()) return out;
  std::array<std::uint32_t, kColorHistogramSize> counts{};
  for (const Hsv8& c : hsv) {
    const auto v = static_cast<std::uint8_t>(std::min(255L, std::lround(c.v * value_gain)));
    ++counts[hueBin(c.h)];
    ++counts[kHueBins + svBin(c.s)];
    ++counts[kHueBins + kSaturationBins + svBin(v)];
  }
  const double scale = 100.0 / hsv.size();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(counts[i] * scale);
  return out;
}

}  // namespace

std::vector<float> colorHistogram(const io::Cloud& cloud) { return binned(finiteHsv(cloud), 1.0); }

std::vector<float> colorHistogramValueNormalised(const io::Cloud& cloud) {
  const std::vector<Hsv8> hsv = finiteHsv(cloud);
  std::array<std::uint32_t, 256> v_count{};
  for (const Hsv8& c : hsv) ++v_count[c.v];
  // The lower median: an exact integer, the same on every machine.
  std::size_t seen = 0, median = 0;
  while (median < 255 && (seen += v_count[median]) * 2 < hsv.size()) ++median;
  return binned(hsv, median > 0 ? 128.0 / median : 1.0);
}

}  // namespace ccvfh::describe
