// The Washington image releases end to end on the shared real frames: a crop and its full frame
// with the mask are one cloud and one descriptor, and the objects have their real sizes.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>

#include <gtest/gtest.h>

#include "describe/descriptor.hpp"
#include "describe/principal_extents.hpp"
#include "describe/surface.hpp"
#include "io/png_codec.hpp"
#include "io/washington_images.hpp"
#include "support/test_support.hpp"

namespace ccvfh::describe {
namespace {
namespace fs = std::filesystem;

void expectSameCloud(const io::LoadedCloud& a, const io::LoadedCloud& b, const std::string& what) {
  ASSERT_EQ(a.cloud->size(), b.cloud->size()) << what;
  EXPECT_EQ(a.pixel_x, b.pixel_x) << what;
  EXPECT_EQ(a.pixel_y, b.pixel_y) << what;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.cloud->size(); ++i) {
    const auto &p = (*a.cloud)[i], &q = (*b.cloud)[i];
    differ += std::memcmp(p.data, q.data, 3 * sizeof(float)) != 0 || p.r != q.r || p.g != q.g || p.b != q.b;
  }
  EXPECT_EQ(differ, 0u) << what << ": points that differ";
}

void expectSameDescriptor(const io::LoadedCloud& a, const io::LoadedCloud& b, const std::string& what) {
  const DescribeOptions opt;  // Color-CVFH
  const std::vector<float> da = describeCloud(a, opt), db = describeCloud(b, opt);
  ASSERT_EQ(da.size(), db.size());
  EXPECT_EQ(std::memcmp(da.data(), db.data(), da.size() * sizeof(float)), 0) << what << ": descriptors differ";
}

// A two-coloured ball of 4 cm radius at 0.8 m in a 640x480 frame, the background 0.5 m behind it;
// the mask is the ball's disc grown by two pixels (leaking background, as the real ones do).
TEST(WashingtonImagesDescribe, ASyntheticCropAndItsFullFrameGiveByteIdenticalDescriptors) {
  test::ScratchDir dir;
  const std::uint32_t w = 640, h = 480, x0 = 250, y0 = 180, cw = 150, ch = 120;
  io::RasterImage rgb{w, h, 3, 8, std::vector<std::uint8_t>(3 * w * h, 90), {}};
  io::RasterImage depth{w, h, 1, 16, {}, std::vector<std::uint16_t>(w * h, 1300)};
  io::RasterImage mask{w, h, 1, 1, std::vector<std::uint8_t>(w * h, 0), {}};
  const double f = 570.3, r = 0.04, zc = 0.8, uc = 330.5, vc = 236.5;
  for (std::uint32_t v = 0; v < h; ++v)
    for (std::uint32_t u = 0; u < w; ++u) {
      const std::size_t i = std::size_t{v} * w + u;
      const double a = (u - uc) / f, b = (v - vc) / f;  // the pixel's ray (a, b, 1) against the sphere
      const double qa = a * a + b * b + 1, qb = -2 * zc, qc = zc * zc - r * r, disc = qb * qb - 4 * qa * qc;
      const double pixels = std::hypot(u - uc, v - vc);
      if (pixels <= r * f / zc + 2) mask.bytes[i] = 1;
      if (disc < 0) continue;
      const double t = (-qb - std::sqrt(disc)) / (2 * qa);
      depth.words[i] = static_cast<std::uint16_t>(std::lround(t * 1000));
      rgb.bytes[3 * i] = a < 0 ? 200 : 40;
      rgb.bytes[3 * i + 1] = 60 + static_cast<std::uint8_t>(v % 50);
      rgb.bytes[3 * i + 2] = b < 0 ? 30 : 180;
    }
  io::writePng(dir / "ball_1_1_1.png", rgb);
  io::writePng(dir / "ball_1_1_1_depth.png", depth);
  io::writePng(dir / "ball_1_1_1_mask.png", mask);
  const auto cut = [&](const io::RasterImage& img) {
    io::RasterImage out{cw, ch, img.channels, img.bit_depth, {}, {}};
    for (std::uint32_t v = 0; v < ch; ++v)
      for (std::uint32_t u = 0; u < cw; ++u)
        for (int c = 0; c < img.channels; ++c) {
          const std::size_t from = (std::size_t{v + y0} * w + u + x0) * img.channels + c;
          if (img.bit_depth == 16) out.words.push_back(img.words[from]);
          else out.bytes.push_back(img.bytes[from]);
        }
    return out;
  };
  io::writePng(dir / "ball_1_1_1_crop.png", cut(rgb));
  io::writePng(dir / "ball_1_1_1_depthcrop.png", cut(depth));
  io::writePng(dir / "ball_1_1_1_maskcrop.png", cut(mask));
  test::writeText(dir / "ball_1_1_1_loc.txt", std::to_string(x0 + 1) + "," + std::to_string(y0 + 1) + "\n");
  const io::LoadedCloud crop = io::loadCloud(dir / "ball_1_1_1_crop.png"), full = io::loadCloud(dir / "ball_1_1_1.png");
  ASSERT_GT(crop.cloud->size(), 1000u);
  for (const auto& p : crop.cloud->points) ASSERT_LT(p.z, 0.85f) << "a leaked background pixel is in the cloud";
  expectSameCloud(crop, full, "ball");
  expectSameDescriptor(crop, full, "ball");
  // The ball's size: a hemisphere seen from the front, 8 cm across, less the 1 % of points that
  // principalExtents trims at each end (about 7 % of a disc's width).
  const auto extents = principalExtents(finiteSurface(crop));
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(extents[k], 0.07f) << k;
    EXPECT_LT(extents[k], 0.08f) << k;
  }
}

TEST(WashingtonImagesDescribe, RealCropsAndFullFramesGiveTheSameCloudAndByteIdenticalDescriptors) {
  CCVFH_REQUIRE_REAL_DATA(root, "wrgbd-object-images/cropped");
  std::vector<fs::path> crops;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (io::washingtonImageForm(e.path()) == io::WashingtonImageForm::kCrop) crops.push_back(e.path());
  std::sort(crops.begin(), crops.end());
  ASSERT_EQ(crops.size(), 10u);
  for (const auto& crop_file : crops) {
    std::string frame;
    io::cutSuffix(crop_file.filename().string(), "_crop.png", frame);
    const fs::path full_file = root.parent_path() / "full" / fs::relative(crop_file.parent_path(), root) / (frame + ".png");
    const io::LoadedCloud crop = io::loadCloud(crop_file);
    const io::LoadedCloud full = io::loadCloud(full_file);
    ASSERT_EQ(full.format, "washington-frame") << full_file;
    ASSERT_EQ(crop.cloud->size(), full.cloud->size()) << frame;
    ASSERT_GT(crop.cloud->size(), 500u) << frame;
    expectSameCloud(crop, full, frame);
    expectSameDescriptor(crop, full, frame);

    const auto extents = principalExtents(finiteSurface(crop));
    std::cout << "[ extents ] " << frame << ": " << crop.cloud->size() << " points, principal extents " << extents[0] * 100
              << " x " << extents[1] * 100 << " x " << extents[2] * 100 << " cm\n";
    if (frame.rfind("apple_", 0) == 0) {
      // An apple is about 7-8 cm across; a camera seeing one side of it sees about its width
      // twice and a shallow cap of its depth.
      EXPECT_GT(extents[0], 0.065f) << frame;
      EXPECT_LT(extents[0], 0.09f) << frame;
      EXPECT_GT(extents[1], 0.06f) << frame;
      EXPECT_LT(extents[1], 0.09f) << frame;
    }
  }
}

}  // namespace
}  // namespace ccvfh::describe
