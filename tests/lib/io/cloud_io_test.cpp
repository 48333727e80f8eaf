#include "io/cloud_io.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/test_support.hpp"

namespace ccvfh::io {
namespace {
using test::ScratchDir;
using test::writeText;

TEST(CloudIo, ReadsWashingtonSampleWithColourAndFrameConversion) {
  CCVFH_REQUIRE_REAL_DATA(path, "wrgbd-sample/banana_1_1_1.pcd");
  const LoadedCloud lc = loadCloud(path);
  EXPECT_EQ(lc.format, "washington-pcd");
  EXPECT_EQ(lc.cloud->size(), 3534u);
  EXPECT_EQ(lc.finite_points, 3534u);
  ASSERT_TRUE(lc.has_pixels);
  // Colour survives the subnormal-float packing: a banana is yellow, not black.
  double r = 0, g = 0, b = 0;
  for (const auto& p : *lc.cloud) { r += p.r; g += p.g; b += p.b; }
  r /= lc.cloud->size(); g /= lc.cloud->size(); b /= lc.cloud->size();
  EXPECT_GT(r, 60.0);
  EXPECT_GT(r, b);
  // Optical frame: depth is +z and in the dataset's 0.6 to 1.2 m range.
  for (const auto& p : *lc.cloud) {
    ASSERT_GT(p.z, 0.3f);
    ASSERT_LT(p.z, 2.0f);
  }
  // Pixel coordinates agree with the documented projection x = (imX - 320) * depth / 570.3.
  const auto& p0 = (*lc.cloud)[0];
  EXPECT_NEAR(p0.x, (lc.pixel_x[0] - 320) * p0.z / 570.3422f, 2e-3);
  EXPECT_NEAR(p0.y, (lc.pixel_y[0] - 240) * p0.z / 570.3422f, 2e-3);
}

TEST(CloudIo, ReadsOrganisedKinectFrameWithNaNs) {
  CCVFH_REQUIRE_REAL_DATA(path, "pcl/milk_cartoon_all_small_clorox.pcd");
  const LoadedCloud lc = loadCloud(path);
  EXPECT_EQ(lc.cloud->width, 640u);
  EXPECT_EQ(lc.cloud->height, 480u);
  EXPECT_EQ(lc.finite_points, 241407u);
  EXPECT_FALSE(lc.cloud->is_dense);
  EXPECT_TRUE(lc.has_color);
}

TEST(CloudIo, ReadsMosdLabels) {
  CCVFH_REQUIRE_REAL_DATA(path, "mosd-learn/learn0.pcd");
  const LabelImage li = loadLabels(path);
  EXPECT_EQ(li.labels.size(), static_cast<std::size_t>(li.width) * li.height);
  bool has_object = false;
  for (auto l : li.labels) has_object |= l >= 20;
  EXPECT_TRUE(has_object);
}

TEST(CloudIo, AsciiBinaryAndCompressedRoundTrip) {
  ScratchDir dir;
  Cloud c;
  c.width = 3; c.height = 2; c.resize(6);
  for (int i = 0; i < 6; ++i) {
    c[i].x = 0.1f * i; c[i].y = -0.2f * i; c[i].z = 1.0f + i;
    c[i].r = static_cast<std::uint8_t>(10 * i); c[i].g = 20; c[i].b = 200;
  }
  c[4].x = c[4].y = c[4].z = std::numeric_limits<float>::quiet_NaN();
  saveCloud(dir / "b.pcd", c);
  const LoadedCloud lc = loadCloud(dir / "b.pcd");
  EXPECT_EQ(lc.cloud->width, 3u);
  EXPECT_EQ(lc.cloud->height, 2u);
  EXPECT_EQ(lc.finite_points, 5u);
  EXPECT_TRUE(std::isnan((*lc.cloud)[4].z));
  EXPECT_FLOAT_EQ((*lc.cloud)[5].z, 6.0f);
  EXPECT_EQ((*lc.cloud)[3].r, 30);
}

TEST(CloudIo, AsciiWithoutColourIsWhite) {
  ScratchDir dir;
  writeText(dir / "a.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                           "0 0 1\nnan nan nan\n");
  const LoadedCloud lc = loadCloud(dir / "a.pcd");
  EXPECT_FALSE(lc.has_color);
  EXPECT_EQ(lc.finite_points, 1u);
  EXPECT_EQ((*lc.cloud)[0].g, 255);
}

class BadPcd : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadPcd, IsAnInputErrorNamingTheFile) {
  ScratchDir dir;
  const auto path = dir / "bad.pcd";
  writeText(path, GetParam().second);
  try {
    loadCloud(path);
    FAIL() << "no error for " << GetParam().first;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.pcd"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadPcd,
    ::testing::Values(
        std::make_pair("empty", ""),
        std::make_pair("garbage", "\x7f" "ELF not a point cloud at all\n"),
        std::make_pair("truncated ascii", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 1\nDATA ascii\n1 2 3\n"),
        std::make_pair("truncated binary", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100\nHEIGHT 1\nDATA binary\nabc"),
        std::make_pair("text in number", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 two 3\n"),
        std::make_pair("no xyz", "FIELDS a\nSIZE 4\nTYPE F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1\n"),
        std::make_pair("points mismatch", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 5\nDATA ascii\n"),
        std::make_pair("bad size", "FIELDS x y z\nSIZE 4 3 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n"),
        std::make_pair("huge claim", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4000000000\nHEIGHT 4000000000\nDATA binary\n"),
        // Found by fuzz_pcd: 66666666666666 had wrapped to 184 million rows, then 3.7 GB were
        // allocated for one row of text.
        std::make_pair("height beyond 32 bits", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 066666666666666\n"
                                                 "DATA ascii\n1 2 3\n"),
        std::make_pair("ascii claim beyond its text", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000000\nHEIGHT 1\n"
                                                       "DATA ascii\n1 2 3\n"),
        std::make_pair("bad compressed", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA binary_compressed\n"
                                          "\x10\x00\x00\x00\x18\x00\x00\x00garbagegarbage!!")));

// Both are told from the header and the file's size, before the header's claim is allocated.
std::string errorOf(const std::string& text) {
  ScratchDir dir;
  writeText(dir / "claim.pcd", text);
  try {
    loadCloud(dir / "claim.pcd");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CloudIo, AHeightBeyond32BitsIsOutOfRangeNotWrapped) {
  const std::string e = errorOf("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 066666666666666\nDATA ascii\n1 2 3\n");
  EXPECT_NE(e.find("HEIGHT 066666666666666 is out of range"), std::string::npos) << e;
}

TEST(CloudIo, AsciiRowsBeyondWhatTheTextCanHoldAreTruncation) {
  const std::string e = errorOf("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000000\nHEIGHT 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(e.find("promises 100000000 points but its 6 bytes of text hold at most 1"), std::string::npos) << e;
}

TEST(CloudIo, MissingFileIsInputError) {
  EXPECT_THROW(loadCloud("/nonexistent/x.pcd"), InputError);
}

}  // namespace
}  // namespace ccvfh::io
