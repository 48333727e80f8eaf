#include "io/washington_images.hpp"

#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "io/png_codec.hpp"
#include "support/test_support.hpp"

namespace ccvfh::io {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;

// A small frame, so that its camera, crop and expected points are easy to state.
constexpr std::uint32_t kW = 40, kH = 30;

CameraIntrinsics smallFrameCamera() {
  CameraIntrinsics c;
  c.fx = 35.0;
  c.fy = 36.0;
  c.cx = 19.5;
  c.cy = 14.5;
  c.width = kW;
  c.height = kH;
  return c;
}

// A whole frame: colour, depth (mm) and mask, pixel i different from every other.
struct Frame {
  RasterImage rgb{kW, kH, 3, 8, std::vector<std::uint8_t>(3 * kW * kH), {}};
  RasterImage depth{kW, kH, 1, 16, {}, std::vector<std::uint16_t>(kW * kH, 0)};
  RasterImage mask{kW, kH, 1, 1, std::vector<std::uint8_t>(kW * kH, 0), {}};
};

// The object fills an ellipse around (20, 14) at 0.7-0.9 m, the background lies at 1.3 m and
// more; a few of the object's pixels have no depth.
Frame syntheticFrame() {
  Frame f;
  for (std::uint32_t v = 0; v < kH; ++v)
    for (std::uint32_t u = 0; u < kW; ++u) {
      const std::size_t i = std::size_t{v} * kW + u;
      f.rgb.bytes[3 * i] = static_cast<std::uint8_t>(u * 6);
      f.rgb.bytes[3 * i + 1] = static_cast<std::uint8_t>(v * 8);
      f.rgb.bytes[3 * i + 2] = static_cast<std::uint8_t>(i % 251);
      const double du = (u - 20.0) / 8.0, dv = (v - 14.0) / 6.0;
      const bool object = du * du + dv * dv <= 1.0;
      f.mask.bytes[i] = object ? 1 : 0;
      f.depth.words[i] = static_cast<std::uint16_t>((object ? 700 : 1300) + 3 * u + 5 * v);
      if (object && (u + v) % 11 == 0) f.depth.words[i] = 0;
    }
  // The mask leaks two pixels of the background past the object's edge, as the real ones do.
  f.mask.bytes[14 * kW + 11] = f.mask.bytes[14 * kW + 29] = 1;
  return f;
}

// The window (x0, y0, w, h) of an image.
RasterImage window(const RasterImage& img, std::uint32_t x0, std::uint32_t y0, std::uint32_t w, std::uint32_t h) {
  RasterImage out{w, h, img.channels, img.bit_depth, {}, {}};
  for (std::uint32_t v = 0; v < h; ++v)
    for (std::uint32_t u = 0; u < w; ++u)
      for (int c = 0; c < img.channels; ++c) {
        const std::size_t from = (std::size_t{v + y0} * img.width + u + x0) * img.channels + c;
        if (img.bit_depth == 16) out.words.push_back(img.words[from]);
        else out.bytes.push_back(img.bytes[from]);
      }
  return out;
}

void writeFull(const fs::path& dir, const std::string& frame, const Frame& f) {
  writePng(dir / (frame + ".png"), f.rgb);
  writePng(dir / (frame + "_depth.png"), f.depth);
  writePng(dir / (frame + "_mask.png"), f.mask);
}

// The crop at 0-based corner (x0, y0), its location written counting from 1 as the dataset does.
void writeCrop(const fs::path& dir, const std::string& frame, const Frame& f, std::uint32_t x0, std::uint32_t y0,
               std::uint32_t w, std::uint32_t h) {
  writePng(dir / (frame + "_crop.png"), window(f.rgb, x0, y0, w, h));
  writePng(dir / (frame + "_depthcrop.png"), window(f.depth, x0, y0, w, h));
  writePng(dir / (frame + "_maskcrop.png"), window(f.mask, x0, y0, w, h));
  test::writeText(dir / (frame + "_loc.txt"), std::to_string(x0 + 1) + "," + std::to_string(y0 + 1) + "\n");
}

LoadOptions smallFrame() { return {{}, smallFrameCamera()}; }

// Same points bit for bit (NaN-free clouds: memcmp is exact), same colours and pixels, same order.
void expectIdentical(const LoadedCloud& a, const LoadedCloud& b) {
  ASSERT_EQ(a.cloud->size(), b.cloud->size());
  EXPECT_EQ(a.pixel_x, b.pixel_x);
  EXPECT_EQ(a.pixel_y, b.pixel_y);
  for (std::size_t i = 0; i < a.cloud->size(); ++i) {
    const auto& p = (*a.cloud)[i];
    const auto& q = (*b.cloud)[i];
    ASSERT_EQ(std::memcmp(p.data, q.data, 3 * sizeof(float)), 0) << "point " << i;
    ASSERT_TRUE(p.r == q.r && p.g == q.g && p.b == q.b) << "point " << i;
  }
}

TEST(WashingtonImages, ACropAndItsFullFrameWithTheMaskAreTheSameCloudPointForPoint) {
  ScratchDir dir;
  const Frame f = syntheticFrame();
  writeFull(dir.path(), "toy_1_1_1", f);
  writeCrop(dir.path(), "toy_1_1_1", f, 9, 6, 24, 18);
  const LoadedCloud crop = loadCloud(dir / "toy_1_1_1_crop.png", smallFrame());
  const LoadedCloud full = loadCloud(dir / "toy_1_1_1.png", smallFrame());
  EXPECT_EQ(crop.format, "washington-crop");
  EXPECT_EQ(full.format, "washington-frame");
  EXPECT_EQ(crop.depth_image, dir / "toy_1_1_1_depthcrop.png");
  // Every mask pixel with a depth but the two leaked ones, 40 cm and more behind the object.
  std::size_t expected = 0, masked_with_depth = 0;
  for (std::size_t i = 0; i < f.mask.bytes.size(); ++i) {
    masked_with_depth += f.mask.bytes[i] && f.depth.words[i];
    expected += f.mask.bytes[i] && f.depth.words[i] && f.depth.words[i] < 1000;
  }
  EXPECT_EQ(masked_with_depth, expected + 2);
  EXPECT_EQ(crop.cloud->size(), expected);
  for (const auto& p : crop.cloud->points) EXPECT_LT(p.z, 1.0f);
  EXPECT_EQ(crop.cloud->height, 1u);
  expectIdentical(crop, full);
  // The first point is the first mask pixel with a depth in frame row order, placed by the frame's
  // camera: the crop's own pixel (u, v) would put it 9 and 6 pixels off.
  std::size_t first = 0;
  while (!(f.mask.bytes[first] && f.depth.words[first])) ++first;
  const double u = first % kW, v = first / kW, z = f.depth.words[first] / 1000.0;
  const auto& p = (*crop.cloud)[0];
  EXPECT_EQ(crop.pixel_x[0], static_cast<int>(u));
  EXPECT_EQ(crop.pixel_y[0], static_cast<int>(v));
  EXPECT_FLOAT_EQ(p.x, static_cast<float>((u - 19.5) * z / 35.0));
  EXPECT_FLOAT_EQ(p.y, static_cast<float>((v - 14.5) * z / 36.0));
  EXPECT_FLOAT_EQ(p.z, static_cast<float>(z));
  EXPECT_EQ(p.r, f.rgb.bytes[3 * first]);
  EXPECT_EQ(p.b, f.rgb.bytes[3 * first + 2]);
}

TEST(WashingtonImages, EightAndSixteenBitMasksAreReadLikeOneBitOnes) {
  ScratchDir dir;
  Frame f = syntheticFrame();
  writeCrop(dir.path(), "a_1_1_1", f, 9, 6, 24, 18);
  EXPECT_EQ(decodePng(test::readText(dir / "a_1_1_1_maskcrop.png"), "m", PngTarget::kMask8).bit_depth, 1);
  const LoadedCloud one_bit = loadCloud(dir / "a_1_1_1_crop.png", smallFrame());
  const std::vector<std::uint8_t> mask = f.mask.bytes;
  for (auto& b : f.mask.bytes) b = b ? 255 : 0;
  f.mask.bit_depth = 8;
  writeCrop(dir.path(), "b_1_1_1", f, 9, 6, 24, 18);
  expectIdentical(one_bit, loadCloud(dir / "b_1_1_1_crop.png", smallFrame()));
  // 16-bit, 0 and 1: reduced to its high byte by libpng, it would read as an empty mask.
  f.mask.bit_depth = 16;
  f.mask.bytes.clear();
  f.mask.words.assign(mask.begin(), mask.end());
  writeCrop(dir.path(), "c_1_1_1", f, 9, 6, 24, 18);
  expectIdentical(one_bit, loadCloud(dir / "c_1_1_1_crop.png", smallFrame()));
}

TEST(WashingtonImages, TheLocationCountsFromOne) {
  ScratchDir dir;
  test::writeText(dir / "l.txt", "276,212\n");
  const CropCorner c = readCropLocation(dir / "l.txt");
  EXPECT_EQ(c.x, 275u);
  EXPECT_EQ(c.y, 211u);
  test::writeText(dir / "l.txt", " 1 , 1 \r\n");
  EXPECT_EQ(readCropLocation(dir / "l.txt").x, 0u);
}

std::string frameErrorOf(const fs::path& colour, const LoadOptions& o) {
  try {
    loadCloud(colour, o);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  return "(no error)";
}

// Each bad frame: one line that names the file at fault and says what is wrong.
TEST(WashingtonImages, BadFramesAreOneLineErrorsNamingTheFile) {
  ScratchDir dir;
  const Frame f = syntheticFrame();
  const auto crop = [&](const std::string& name) {
    writeCrop(dir.path(), name, f, 9, 6, 24, 18);
    return dir / (name + "_crop.png");
  };
  const fs::path no_depth = crop("c_1_1_1");
  fs::remove(dir / "c_1_1_1_depthcrop.png");
  EXPECT_NE(frameErrorOf(no_depth, smallFrame()).find(no_depth.string() + ": has no depth image c_1_1_1_depthcrop.png beside it"),
            std::string::npos);

  const fs::path no_loc = crop("c_1_1_2");
  fs::remove(dir / "c_1_1_2_loc.txt");
  EXPECT_NE(frameErrorOf(no_loc, smallFrame()).find(no_loc.string() + ": has no location file c_1_1_2_loc.txt beside it"),
            std::string::npos);

  const fs::path no_mask = crop("c_1_1_3");
  fs::remove(dir / "c_1_1_3_maskcrop.png");
  EXPECT_NE(frameErrorOf(no_mask, smallFrame()).find("has no mask c_1_1_3_maskcrop.png beside it"), std::string::npos);

  const fs::path outside = crop("c_1_1_4");
  test::writeText(dir / "c_1_1_4_loc.txt", "20,6\n");  // columns 19..42 of a 40-pixel frame
  EXPECT_NE(frameErrorOf(outside, smallFrame())
                .find((dir / "c_1_1_4_loc.txt").string() + ": puts the 24x18 crop at (20, 6), counting from 1, outside the 40x30 frame"),
            std::string::npos);
  test::writeText(dir / "c_1_1_4_loc.txt", "0,6\n");
  EXPECT_NE(frameErrorOf(outside, smallFrame()).find("at column or row 0"), std::string::npos);
  test::writeText(dir / "c_1_1_4_loc.txt", "ten,six\n");
  EXPECT_NE(frameErrorOf(outside, smallFrame()).find("c_1_1_4_loc.txt: is not one line \"x,y\""), std::string::npos);
  // Without a camera size the frame is the Washington Kinect's 640x480.
  test::writeText(dir / "c_1_1_4_loc.txt", "620,6\n");
  EXPECT_NE(frameErrorOf(outside, {}).find("outside the 640x480 frame"), std::string::npos);

  const fs::path wrong_size = crop("c_1_1_5");
  writePng(dir / "c_1_1_5_maskcrop.png", window(f.mask, 0, 0, 24, 17));
  EXPECT_NE(frameErrorOf(wrong_size, smallFrame())
                .find((dir / "c_1_1_5_maskcrop.png").string() + ": is 24x17 but its colour image c_1_1_5_crop.png is 24x18"),
            std::string::npos);

  const fs::path empty = crop("c_1_1_6");
  writePng(dir / "c_1_1_6_maskcrop.png", RasterImage{24, 18, 1, 1, std::vector<std::uint8_t>(24 * 18, 0), {}});
  EXPECT_NE(frameErrorOf(empty, smallFrame()).find((dir / "c_1_1_6_maskcrop.png").string() + ": has no object pixel"),
            std::string::npos);

  const fs::path colour_mask = crop("c_1_1_7");
  writePng(dir / "c_1_1_7_maskcrop.png", window(f.rgb, 0, 0, 24, 18));
  EXPECT_NE(frameErrorOf(colour_mask, smallFrame()).find("has colour channels, not a single-channel mask"), std::string::npos);

  EXPECT_NE(frameErrorOf(dir / "c_1_1_7_depthcrop.png", smallFrame()).find("pass its colour image c_1_1_7_crop.png"),
            std::string::npos);

  writeFull(dir.path(), "full_1_1_1", f);
  writePng(dir / "full_1_1_1_mask.png", window(f.mask, 0, 0, 39, 30));
  EXPECT_NE(frameErrorOf(dir / "full_1_1_1.png", smallFrame()).find("full_1_1_1_mask.png: is 39x30 but its colour image"),
            std::string::npos);
  EXPECT_NE(frameErrorOf(dir / "full_1_1_1_mask.png", smallFrame()).find("is the mask of a Washington frame"), std::string::npos);
  // A full frame whose mask is missing (its location file says it is one): not the whole frame.
  writeFull(dir.path(), "full_1_1_2", f);
  fs::remove(dir / "full_1_1_2_mask.png");
  test::writeText(dir / "full_1_1_2_loc.txt", "1,1\n");
  EXPECT_NE(frameErrorOf(dir / "full_1_1_2.png", smallFrame()).find("has no mask full_1_1_2_mask.png beside it"), std::string::npos);
}

TEST(WashingtonImages, NoDepthUnderTheMaskIsAnError) {
  ScratchDir dir;
  Frame f = syntheticFrame();
  for (std::size_t i = 0; i < f.mask.bytes.size(); ++i)
    if (f.mask.bytes[i]) f.depth.words[i] = 0;
  writeFull(dir.path(), "n_1_1_1", f);
  EXPECT_NE(frameErrorOf(dir / "n_1_1_1.png", smallFrame()).find("n_1_1_1_depth.png: has no depth under the mask's"),
            std::string::npos);
}

TEST(WashingtonImages, AnExplicitDepthImageMakesAFrameAnOrdinaryPair) {
  ScratchDir dir;
  const Frame f = syntheticFrame();
  writeFull(dir.path(), "p_1_1_1", f);
  const LoadedCloud pair = loadCloud(dir / "p_1_1_1.png", {dir / "p_1_1_1_depth.png", smallFrameCamera()});
  EXPECT_EQ(pair.format, "rgbd-pair");
  EXPECT_EQ(pair.cloud->size(), std::size_t{kW} * kH);
}

// The shared real frames: the same frames in both releases. Whether _loc.txt counts from 0 or 1
// is read off them: at the corner counted from 1 every colour and depth pixel of the crop is
// its frame's; one pixel off (counting from 0), most are not.
TEST(WashingtonImages, RealCropsAreWindowsOfTheirFramesAtTheLocationCountedFromOne) {
  CCVFH_REQUIRE_REAL_DATA(root, "wrgbd-object-images/cropped");
  std::size_t frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    std::string frame;
    if (!cutSuffix(e.path().filename().string(), "_loc.txt", frame)) continue;
    const fs::path crop_dir = e.path().parent_path();
    const fs::path full_dir = root.parent_path() / "full" / fs::relative(crop_dir, root);
    const RasterImage crop = readPng(crop_dir / (frame + "_crop.png"), PngTarget::kRgb8);
    const RasterImage crop_depth = readPng(crop_dir / (frame + "_depthcrop.png"), PngTarget::kDepth16);
    const RasterImage full = readPng(full_dir / (frame + ".png"), PngTarget::kRgb8);
    const RasterImage full_depth = readPng(full_dir / (frame + "_depth.png"), PngTarget::kDepth16);
    const CropCorner c = readCropLocation(e.path());
    for (std::uint32_t shift : {0u, 1u}) {  // 1: the corner as if the file counted from 0
      std::size_t differ = 0;
      for (std::uint32_t v = 0; v < crop.height; ++v)
        for (std::uint32_t u = 0; u < crop.width; ++u) {
          const std::size_t i = std::size_t{v} * crop.width + u;
          const std::size_t j = std::size_t{v + c.y + shift} * full.width + u + c.x + shift;
          differ += std::memcmp(&crop.bytes[3 * i], &full.bytes[3 * j], 3) != 0 || crop_depth.words[i] != full_depth.words[j];
        }
      if (shift == 0) EXPECT_EQ(differ, 0u) << frame << ": pixels that differ at the corner counted from 1";
      else EXPECT_GT(differ, crop.width * crop.height / 2) << frame << ": counted from 0 it would match too";
    }
    ++frames;
  }
  EXPECT_EQ(frames, 10u);
}

// "Depth registered to colour", as the dataset says: on each real full frame the depth edges lie
// on the colour edges. Edge pixels of both are counted where they coincide, the depth image
// shifted by up to 6 pixels each way; the best shift is within 2 pixels of none (the Kinect's raw,
// unregistered depth is off by the baseline between its two cameras).
TEST(WashingtonImages, RealDepthIsRegisteredToColour) {
  CCVFH_REQUIRE_REAL_DATA(root, "wrgbd-object-images/full");
  std::size_t frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    std::string frame;
    if (!cutSuffix(e.path().filename().string(), "_mask.png", frame)) continue;
    const RasterImage rgb = readPng(e.path().parent_path() / (frame + ".png"), PngTarget::kRgb8);
    const RasterImage depth = readPng(e.path().parent_path() / (frame + "_depth.png"), PngTarget::kDepth16);
    const int w = static_cast<int>(rgb.width), h = static_cast<int>(rgb.height);
    std::vector<std::uint8_t> colour_edge(rgb.width * rgb.height), depth_edge(colour_edge.size());
    const auto grey = [&](int u, int v) {
      const std::size_t i = 3 * (std::size_t(v) * w + u);
      return rgb.bytes[i] + rgb.bytes[i + 1] + rgb.bytes[i + 2];
    };
    const auto d = [&](int u, int v) { return static_cast<int>(depth.words[std::size_t(v) * w + u]); };
    for (int v = 1; v + 1 < h; ++v)
      for (int u = 1; u + 1 < w; ++u) {
        colour_edge[v * w + u] = std::abs(grey(u + 1, v) - grey(u - 1, v)) + std::abs(grey(u, v + 1) - grey(u, v - 1)) > 120;
        const bool valid = d(u - 1, v) && d(u + 1, v) && d(u, v - 1) && d(u, v + 1);
        depth_edge[v * w + u] = valid && (std::abs(d(u + 1, v) - d(u - 1, v)) > 30 || std::abs(d(u, v + 1) - d(u, v - 1)) > 30);
      }
    int best = -1, best_du = 0, best_dv = 0;
    for (int dv = -6; dv <= 6; ++dv)
      for (int du = -6; du <= 6; ++du) {
        int together = 0;
        for (int v = 8; v < h - 8; ++v)
          for (int u = 8; u < w - 8; ++u) together += depth_edge[v * w + u] && colour_edge[(v + dv) * w + u + du];
        if (together > best) { best = together; best_du = du; best_dv = dv; }
      }
    EXPECT_LE(std::abs(best_du), 2) << frame;
    EXPECT_LE(std::abs(best_dv), 2) << frame;
    ++frames;
  }
  EXPECT_EQ(frames, 11u);
}

}  // namespace
}  // namespace ccvfh::io
