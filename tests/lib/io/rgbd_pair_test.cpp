#include "io/rgbd_pair.hpp"

#include <cmath>
#include <csetjmp>
#include <cstdio>

#include <gtest/gtest.h>
#include <jpeglib.h>

#include "io/input_error.hpp"
#include "io/png_codec.hpp"
#include "support/test_support.hpp"

namespace ccvfh::io {
namespace {
using test::ScratchDir;

RasterImage rgbImage(std::uint32_t w, std::uint32_t h) {
  RasterImage img{w, h, 3, 8, {}, {}};
  for (std::uint32_t i = 0; i < w * h; ++i) {
    img.bytes.push_back(static_cast<std::uint8_t>(10 * i));
    img.bytes.push_back(static_cast<std::uint8_t>(100 + i));
    img.bytes.push_back(static_cast<std::uint8_t>(200 - i));
  }
  return img;
}

RasterImage depthImage(std::uint32_t w, std::uint32_t h, std::uint16_t value) {
  RasterImage img{w, h, 1, 16, {}, std::vector<std::uint16_t>(std::size_t{w} * h, value)};
  return img;
}

// A small camera so that the expected points are easy to state.
CameraIntrinsics smallCamera() {
  CameraIntrinsics c;
  c.fx = 2.0;
  c.fy = 4.0;
  c.cx = 1.0;
  c.cy = 0.5;
  c.depth_scale = 1000.0;
  return c;
}

TEST(PngCodec, SixteenBitDepthRoundTripsExactly) {
  RasterImage d = depthImage(5, 3, 0);
  for (std::size_t i = 0; i < d.words.size(); ++i) d.words[i] = static_cast<std::uint16_t>(i * 4099 + 1);
  const RasterImage back = decodePng(encodePng(d), "d.png", PngTarget::kDepth16);
  EXPECT_EQ(back.width, 5u);
  EXPECT_EQ(back.height, 3u);
  EXPECT_EQ(back.words, d.words);
}

TEST(PngCodec, EncodingIsDeterministicAndColourRoundTrips) {
  const RasterImage c = rgbImage(7, 2);
  EXPECT_EQ(encodePng(c), encodePng(c));
  EXPECT_EQ(decodePng(encodePng(c), "c.png", PngTarget::kRgb8).bytes, c.bytes);
}

TEST(PngCodec, GreyPngIsReadAsColour) {
  RasterImage g{2, 1, 1, 8, {7, 200}, {}};
  const RasterImage back = decodePng(encodePng(g), "g.png", PngTarget::kRgb8);
  EXPECT_EQ(back.bytes, (std::vector<std::uint8_t>{7, 7, 7, 200, 200, 200}));
}

TEST(PngCodec, DamagedPngsAreOneLineErrors) {
  EXPECT_THROW(decodePng("not a png at all", "x.png", PngTarget::kRgb8), InputError);
  const std::string good = encodePng(rgbImage(16, 16));
  try {
    decodePng(good.substr(0, good.size() / 2), "cut.png", PngTarget::kRgb8);
    FAIL() << "a truncated PNG was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.png"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(RgbdPair, KnownPixelGivesTheKnownPoint) {
  ScratchDir dir;
  RasterImage d = depthImage(4, 3, 0);
  d.words[1 * 4 + 3] = 1500;  // pixel (u 3, v 1): 1.5 m
  d.words[0] = 800;
  writePng(dir / "f_7.png", rgbImage(4, 3));
  writePng(dir / "f_7_depth.png", d);
  const LoadedCloud lc = loadCloud(dir / "f_7.png", {{}, smallCamera()});
  EXPECT_EQ(lc.format, "rgbd-pair");
  EXPECT_EQ(lc.depth_image, dir / "f_7_depth.png");
  ASSERT_EQ(lc.cloud->width, 4u);
  ASSERT_EQ(lc.cloud->height, 3u);
  EXPECT_EQ(lc.finite_points, 2u);
  const auto& p = (*lc.cloud)[1 * 4 + 3];
  EXPECT_FLOAT_EQ(p.z, 1.5f);
  EXPECT_FLOAT_EQ(p.x, static_cast<float>((3 - 1.0) * 1.5 / 2.0));
  EXPECT_FLOAT_EQ(p.y, static_cast<float>((1 - 0.5) * 1.5 / 4.0));
  EXPECT_EQ(p.r, 10 * 7);
  EXPECT_EQ(p.g, 100 + 7);
  EXPECT_EQ(p.b, 200 - 7);
  const auto& q = (*lc.cloud)[0];
  EXPECT_FLOAT_EQ(q.x, static_cast<float>(-1.0 * 0.8 / 2.0));
  EXPECT_TRUE(std::isnan((*lc.cloud)[1].z));  // depth 0: no return
}

TEST(RgbdPair, WithoutColourThePointsAreTheSameAndWhite) {
  ScratchDir dir;
  RasterImage d = depthImage(4, 3, 900);
  d.words[5] = 0;
  writePng(dir / "f_7.png", rgbImage(4, 3));
  writePng(dir / "f_7_depth.png", d);
  LoadOptions geometry{{}, smallCamera()};
  geometry.colour = false;
  const LoadedCloud full = loadCloud(dir / "f_7.png", {{}, smallCamera()});
  const LoadedCloud bare = loadCloud(dir / "f_7.png", geometry);
  EXPECT_TRUE(full.has_color);
  EXPECT_FALSE(bare.has_color);
  ASSERT_EQ(bare.cloud->size(), full.cloud->size());
  EXPECT_EQ(bare.finite_points, full.finite_points);
  for (std::size_t i = 0; i < full.cloud->size(); ++i) {
    const auto &a = (*full.cloud)[i], &b = (*bare.cloud)[i];
    EXPECT_EQ(std::isnan(a.z), std::isnan(b.z));
    if (!std::isnan(a.z)) {
      EXPECT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z);
    }
    EXPECT_TRUE(b.r == 255 && b.g == 255 && b.b == 255);
  }
  // The colour image is not read at all: a damaged one does not matter.
  test::writeText(dir / "f_7.png", "not a png");
  EXPECT_EQ(loadCloud(dir / "f_7.png", geometry).finite_points, full.finite_points);
}

TEST(RgbdPair, DepthPointsAreTheCloudsFinitePointsWithTheirPixels) {
  ScratchDir dir;
  RasterImage d = depthImage(5, 4, 0);
  for (std::size_t i = 0; i < d.words.size(); ++i) d.words[i] = i % 3 == 1 ? 0 : static_cast<std::uint16_t>(700 + 37 * i);
  writePng(dir / "f_8.png", rgbImage(5, 4));
  writePng(dir / "f_8_depth.png", d);
  LoadOptions geometry{dir / "f_8_depth.png", smallCamera()};
  geometry.colour = false;
  const LoadedCloud lc = loadCloud(dir / "f_8.png", geometry);
  const PixelPoints pp = loadDepthPoints(dir / "f_8.png", dir / "f_8_depth.png", smallCamera());
  EXPECT_EQ(pp.width, 5u);
  EXPECT_EQ(pp.height, 4u);
  ASSERT_EQ(pp.at_pixel.size(), lc.cloud->size());
  ASSERT_EQ(pp.points.size(), lc.finite_points);
  std::size_t next = 0;
  for (std::size_t i = 0; i < lc.cloud->size(); ++i) {
    const auto& p = (*lc.cloud)[i];
    if (std::isnan(p.z)) {
      EXPECT_EQ(pp.at_pixel[i], -1);
      continue;
    }
    ASSERT_EQ(pp.at_pixel[i], static_cast<std::int32_t>(next));
    const Eigen::Vector3f& q = pp.points[next++];
    EXPECT_TRUE(q.x() == p.x && q.y() == p.y && q.z() == p.z) << "pixel " << i;  // the same floats, bit for bit
  }
  // The same errors as the cloud's.
  auto messages = [&](const std::filesystem::path& depth) {
    std::string of_cloud = "(no error)", of_points = "(no error)";
    try {
      loadCloud(dir / "f_8.png", {depth, smallCamera(), false});
    } catch (const InputError& e) {
      of_cloud = e.what();
    }
    try {
      loadDepthPoints(dir / "f_8.png", depth, smallCamera());
    } catch (const InputError& e) {
      of_points = e.what();
    }
    EXPECT_NE(of_points, "(no error)");
    EXPECT_EQ(of_points, of_cloud);
  };
  messages(dir / "none_depth.png");
  writePng(dir / "f_8_depth.png", depthImage(5, 4, 0));
  messages(dir / "f_8_depth.png");
  test::writeText(dir / "f_8_depth.png", "garbage");
  messages(dir / "f_8_depth.png");
}

TEST(RgbdPair, DefaultCameraIsTheWashingtonKinect) {
  ScratchDir dir;
  RasterImage d = depthImage(640, 480, 0);
  d.words[240 * 640 + 320] = 1000;
  d.words[240 * 640 + 570] = 1000;  // 250 px right of the centre
  writePng(dir / "k.png", rgbImage(640, 480));
  writePng(dir / "k_depth.png", d);
  const LoadedCloud lc = loadCloud(dir / "k.png");
  EXPECT_FLOAT_EQ((*lc.cloud)[240 * 640 + 320].x, 0.0f);
  EXPECT_NEAR((*lc.cloud)[240 * 640 + 570].x, 250.0 / 570.3, 1e-6);
}

TEST(RgbdPair, TumDepthScaleAndAnExplicitDepthPath) {
  ScratchDir dir;
  writePng(dir / "rgb.png", rgbImage(2, 2));
  writePng(dir / "depth.png", depthImage(2, 2, 5000));
  CameraIntrinsics tum = smallCamera();
  tum.depth_scale = 5000.0;
  const LoadedCloud lc = loadCloud(dir / "rgb.png", {dir / "depth.png", tum});
  EXPECT_FLOAT_EQ((*lc.cloud)[0].z, 1.0f);
}

// libjpeg's compressor, to make a real JPEG for the decoder.
void writeJpeg(const std::filesystem::path& path, const RasterImage& rgb) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  jpeg_stdio_dest(&c, f);
  c.image_width = rgb.width;
  c.image_height = rgb.height;
  c.input_components = 3;
  c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 100, TRUE);
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(rgb.bytes.data() + std::size_t{c.next_scanline} * rgb.width * 3);
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::fclose(f);
}

TEST(RgbdPair, JpegColourWithPngDepth) {
  ScratchDir dir;
  RasterImage flat{8, 8, 3, 8, std::vector<std::uint8_t>(8 * 8 * 3, 0), {}};
  for (std::size_t i = 0; i < flat.bytes.size(); i += 3) flat.bytes[i] = 200;  // red
  writeJpeg(dir / "c.jpg", flat);
  writePng(dir / "c_depth.png", depthImage(8, 8, 900));
  const LoadedCloud lc = loadCloud(dir / "c.jpg");
  EXPECT_EQ(lc.finite_points, 64u);
  EXPECT_NEAR((*lc.cloud)[9].r, 200, 3);
  EXPECT_NEAR((*lc.cloud)[9].g, 0, 3);
}

std::string errorOf(const std::filesystem::path& colour, const LoadOptions& o = {}) {
  try {
    loadCloud(colour, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RgbdPair, BadPairsAreOneLineErrors) {
  ScratchDir dir;
  writePng(dir / "a.png", rgbImage(4, 3));
  EXPECT_NE(errorOf(dir / "a.png").find("has no depth image a_depth.png beside it"), std::string::npos);
  RasterImage eight{4, 3, 1, 8, std::vector<std::uint8_t>(12, 9), {}};
  writePng(dir / "a_depth.png", eight);
  EXPECT_NE(errorOf(dir / "a.png").find("is an 8-bit image, not a 16-bit depth image"), std::string::npos);
  writePng(dir / "a_depth.png", depthImage(5, 3, 100));
  EXPECT_NE(errorOf(dir / "a.png").find("is 5x3 but its colour image a.png is 4x3"), std::string::npos);
  writePng(dir / "a_depth.png", depthImage(4, 3, 0));
  EXPECT_NE(errorOf(dir / "a.png").find("has no valid depth (every pixel is 0)"), std::string::npos);
  EXPECT_NE(errorOf(dir / "a_depth.png").find("is the depth half of an RGB-D pair"), std::string::npos);
  test::writeText(dir / "a_depth.png", "garbage");
  EXPECT_NE(errorOf(dir / "a.png").find("is not a PNG image"), std::string::npos);
  writePng(dir / "a_depth.png", depthImage(4, 3, 100));
  CameraIntrinsics vga;
  vga.width = 640;
  vga.height = 480;
  EXPECT_NE(errorOf(dir / "a.png", {{}, vga}).find("but the camera is 640x480"), std::string::npos);
}

TEST(CameraIntrinsics, ReadsAFileAndRefusesTyposAndBadValues) {
  ScratchDir dir;
  test::writeText(dir / "tum.json", R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "depth_scale": 5000})");
  const CameraIntrinsics c = readCameraIntrinsics(dir / "tum.json");
  EXPECT_EQ(c.fx, 525);
  EXPECT_EQ(c.depth_scale, 5000);
  EXPECT_EQ(c.width, 0u);
  test::writeText(dir / "typo.json", R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "depth_scal": 5000})");
  EXPECT_THROW(readCameraIntrinsics(dir / "typo.json"), InputError);
  test::writeText(dir / "zero.json", R"({"fx": 0, "fy": 525, "cx": 319.5, "cy": 239.5, "depth_scale": 1000})");
  EXPECT_THROW(readCameraIntrinsics(dir / "zero.json"), InputError);
}

TEST(RgbdPair, ReadsARealWashingtonScenesFrame) {
  CCVFH_REQUIRE_REAL_DATA(frame, "wrgbd-scenes/table_1/table_1_1.png");
  const LoadedCloud lc = loadCloud(frame);
  EXPECT_EQ(lc.cloud->width, 640u);
  EXPECT_EQ(lc.cloud->height, 480u);
  EXPECT_GT(lc.finite_points, 100000u);
  // A tabletop frame: most depths between 0.5 and 3 m.
  std::size_t in_range = 0;
  for (const auto& p : *lc.cloud) in_range += std::isfinite(p.z) && p.z > 0.5f && p.z < 3.0f;
  EXPECT_GT(in_range, lc.finite_points * 9 / 10);
}

}  // namespace
}  // namespace ccvfh::io
