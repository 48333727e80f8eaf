#pragma once
// The colour part C of Color-CVFH (seed paper, section II.B): a 192-bin global HSV histogram.
// Exact definition in docs/describe.md ("Colour histogram").
#include <array>
#include <cstdint>
#include <vector>

#include "io/cloud_io.hpp"

namespace ccvfh::describe {

struct Hsv8 {
  std::uint8_t h = 0;  // 0..179 (degrees / 2), OpenCV's 8-bit convention
  std::uint8_t s = 0;  // 0..255
  std::uint8_t v = 0;  // 0..255
};

// RGB -> HSV bit-exactly as OpenCV's 8-bit cv::cvtColor(COLOR_RGB2HSV) (tested against it on
// all 2^24 colours). Reimplemented so that describing a cloud needs no image round trip.
Hsv8 rgbToHsv8(std::uint8_t r, std::uint8_t g, std::uint8_t b);

constexpr std::size_t kHueBins = 90, kSaturationBins = 51, kValueBins = 51;
constexpr std::size_t kColorHistogramSize = kHueBins + kSaturationBins + kValueBins;  // 192

// Bin of each channel: hue floor(h/2) (0..89), saturation and value min(floor(x/5), 50), so
// the last S/V bin holds 250..255.
inline std::size_t hueBin(std::uint8_t h) { return h / 2u; }
inline std::size_t svBin(std::uint8_t x) { return x / 5u < 50u ? x / 5u : 50u; }

// Histogram of the finite points' colours: [0, 90) hue, [90, 141) saturation, [141, 192)
// value; each of the three parts sums to 100 (PCL's VFH convention), so the result does not
// depend on the point count. All zeros when there is no finite point.
std::vector<float> colorHistogram(const io::Cloud& cloud);

// The same with each point's value V scaled by 128 / (the cloud's median V) before binning (and
// clamped to 255), so that an object seen darker or brighter as a whole (exposure, the light's
// direction, a neighbour's shadow) keeps its value histogram; hue and saturation are unchanged.
// `--color-value-norm median` (docs/describe.md); the paper's histogram is colorHistogram above.
std::vector<float> colorHistogramValueNormalised(const io::Cloud& cloud);

}  // namespace ccvfh::describe
