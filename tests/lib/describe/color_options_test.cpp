// The two colour-part variants of issue 14's study (docs/scenes.md): the outline left out
// (--color-outline-trim) and the value channel normalised per object (--color-value-norm).
// Both are off by default, and then the paper's histogram and parameters are unchanged.
#include <cmath>

#include <gtest/gtest.h>

#include "describe/color_histogram.hpp"
#include "describe/color_outline.hpp"
#include "describe/descriptor.hpp"
#include "io/input_error.hpp"

namespace ccvfh::describe {
namespace color_options_test {  // named: the unity build puts this file beside the other describe tests
namespace {

// An organised w x h patch at 1 m, red on its one-pixel border and green inside.
io::LoadedCloud patch(int w, int h) {
  io::LoadedCloud c;
  c.cloud.reset(new io::Cloud);
  c.cloud->width = w;
  c.cloud->height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      pcl::PointXYZRGB p;
      p.x = (x - w / 2) * 0.002f;
      p.y = (y - h / 2) * 0.002f;
      p.z = 1.0f;
      const bool border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
      p.r = border ? 255 : 0;
      p.g = border ? 0 : 255;
      p.b = 0;
      c.cloud->push_back(p);
    }
  c.cloud->width = w;
  c.cloud->height = h;
  c.has_color = true;
  c.finite_points = c.cloud->size();
  return c;
}

TEST(ColorOutline, TrimLeavesTheOutlineOut) {
  const io::LoadedCloud c = patch(20, 20);
  EXPECT_EQ(colorInterior(c, 0).size(), 400u);
  const io::Cloud inside = colorInterior(c, 1);
  EXPECT_EQ(inside.size(), 18u * 18u);
  for (const auto& p : inside) EXPECT_EQ(p.r, 0);  // no border point left
  EXPECT_EQ(colorInterior(c, 2).size(), 16u * 16u);
  // Red has hue 0, green hue 60 (bin 30): trimmed, the hue part is all green.
  const auto h = colorHistogram(inside);
  EXPECT_FLOAT_EQ(h[30], 100.0f);
  EXPECT_FLOAT_EQ(h[0], 0.0f);
}

TEST(ColorOutline, AThinObjectOrOneWithoutAPixelGridKeepsEveryPoint) {
  EXPECT_EQ(colorInterior(patch(4, 40), 2).size(), 160u);  // two erosions leave nothing
  io::LoadedCloud flat = patch(20, 20);
  flat.cloud->width = 400;
  flat.cloud->height = 1;  // no grid
  EXPECT_EQ(colorInterior(flat, 1).size(), 400u);
}

TEST(ColorValueNorm, AnObjectSeenDarkerKeepsItsHistogram) {
  io::LoadedCloud bright = patch(10, 10), dark = patch(10, 10);
  for (std::size_t i = 0; i < bright.cloud->size(); ++i) {
    auto& b = bright.cloud->points[i];
    auto& d = dark.cloud->points[i];
    b.r = d.r = 0;
    b.g = static_cast<std::uint8_t>(120 + i % 40);  // V 120..159
    d.g = static_cast<std::uint8_t>(b.g / 2);         // the same surface at half the light
    b.b = d.b = 0;
  }
  EXPECT_NE(colorHistogram(*bright.cloud), colorHistogram(*dark.cloud));
  const auto a = colorHistogramValueNormalised(*bright.cloud), b = colorHistogramValueNormalised(*dark.cloud);
  // The value parts agree to within the rounding of halving (each bin is 5 levels wide).
  float moved = 0;
  for (std::size_t i = kHueBins + kSaturationBins; i < kColorHistogramSize; ++i) moved += std::abs(a[i] - b[i]);
  EXPECT_LT(moved, 30.0f);
  // Without it, the whole value part moves (bins 24-31 against 12-15).
  const auto raw_a = colorHistogram(*bright.cloud), raw_b = colorHistogram(*dark.cloud);
  float raw_moved = 0;
  for (std::size_t i = kHueBins + kSaturationBins; i < kColorHistogramSize; ++i) raw_moved += std::abs(raw_a[i] - raw_b[i]);
  EXPECT_GT(raw_moved, 190.0f);
}

TEST(ColorOptions, OffByDefaultAndNamedInTheParametersOnlyWhenSet) {
  DescribeOptions o;
  EXPECT_FALSE(descriptorParameters(o).contains("color_outline_trim_px"));
  EXPECT_FALSE(descriptorParameters(o).contains("color_value_norm"));
  o.color_outline_trim = 2;
  o.color_value_norm = "median";
  EXPECT_EQ(descriptorParameters(o)["color_outline_trim_px"], 2);
  EXPECT_EQ(descriptorParameters(o)["color_value_norm"], "median");
  o.color_value_norm = "mean";
  EXPECT_THROW(o.check(), io::InputError);
  o.color_value_norm = "none";
  o.color_outline_trim = -1;
  EXPECT_THROW(o.check(), io::InputError);
}

}  // namespace
}  // namespace color_options_test
}  // namespace ccvfh::describe
