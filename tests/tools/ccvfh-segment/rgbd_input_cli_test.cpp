// ccvfh-segment on RGB-D image pairs: the same scene as a PCD and as a colour + depth PNG pair
// gives the same objects; bad pairs are one line and exit 2.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/png_codec.hpp"
#include "lib/segment/synthetic_scene.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

// The default synthetic scene as the PNG pair a Kinect recorder would write (depth in mm).
void writePair(const ScratchDir& dir, const std::string& stem) {
  const auto scene = test::defaultScene();
  const io::Cloud& c = *scene.cloud;
  io::RasterImage rgb{c.width, c.height, 3, 8, {}, {}}, depth{c.width, c.height, 1, 16, {}, {}};
  for (const auto& p : c) {
    rgb.bytes.insert(rgb.bytes.end(), {p.r, p.g, p.b});
    depth.words.push_back(std::isfinite(p.z) ? static_cast<std::uint16_t>(std::lround(p.z * 1000.0f)) : 0);
  }
  io::writePng(dir / (stem + ".png"), rgb);
  io::writePng(dir / (stem + "_depth.png"), depth);
  io::saveCloud(dir / (stem + ".pcd"), c);
  // renderScene's camera: f scaled from 570.3 at 640 px, centre of the frame.
  test::writeText(dir / "camera.json", R"({"fx": 285.15, "fy": 285.15, "cx": 160, "cy": 120, "depth_scale": 1000})");
}

TEST(SegmentRgbdCli, APngPairGivesTheSameObjectsAsThePcd) {
  ScratchDir dir;
  writePair(dir, "scene_3");
  const auto a = runTool("ccvfh-segment", shellQuote((dir / "scene_3.pcd").string()) + " --output " +
                                              shellQuote((dir / "from-pcd").string()));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = runTool("ccvfh-segment", shellQuote((dir / "scene_3.png").string()) + " --camera " +
                                              shellQuote((dir / "camera.json").string()) + " --output " +
                                              shellQuote((dir / "from-png").string()));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(test::readText(dir / "from-pcd/segments.json"));
  const auto jb = nlohmann::json::parse(test::readText(dir / "from-png/segments.json"));
  EXPECT_EQ(jb["input"]["format"], "rgbd-pair");
  EXPECT_EQ(jb["input"]["camera"]["fx"], 285.15);
  EXPECT_EQ(jb["input"]["depth_image"], (dir / "scene_3_depth.png").string());
  ASSERT_EQ(ja["objects"].size(), jb["objects"].size());
  for (std::size_t k = 0; k < ja["objects"].size(); ++k)
    EXPECT_EQ(ja["objects"][k]["pixel_box"], jb["objects"][k]["pixel_box"]) << k;
}

void expectOneLineExit2(const std::string& args, const std::string& needle) {
  const auto r = runTool("ccvfh-segment", args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(SegmentRgbdCli, BadPairsAreOneLineAndExit2AndWriteNothing) {
  ScratchDir dir;
  writePair(dir, "f");
  const std::string out = " --output " + shellQuote((dir / "out").string());
  const std::string png = shellQuote((dir / "f.png").string());
  expectOneLineExit2(png + " --depth " + shellQuote((dir / "nope.png").string()) + out, "has no depth image nope.png");
  expectOneLineExit2(shellQuote((dir / "f_depth.png").string()) + out, "is the depth half of an RGB-D pair");
  io::writePng(dir / "eight.png", io::RasterImage{320, 240, 1, 8, std::vector<std::uint8_t>(320 * 240, 50), {}});
  expectOneLineExit2(png + " --depth " + shellQuote((dir / "eight.png").string()) + out, "not a 16-bit depth image");
  io::writePng(dir / "small.png", io::RasterImage{32, 24, 1, 16, {}, std::vector<std::uint16_t>(32 * 24, 900)});
  expectOneLineExit2(png + " --depth " + shellQuote((dir / "small.png").string()) + out, "is 32x24 but its colour image");
  io::writePng(dir / "zero.png", io::RasterImage{320, 240, 1, 16, {}, std::vector<std::uint16_t>(320 * 240, 0)});
  expectOneLineExit2(png + " --depth " + shellQuote((dir / "zero.png").string()) + out, "every pixel is 0");
  test::writeText(dir / "broken.png", "\x89PNG\r\n\x1a\n but then nothing");
  expectOneLineExit2(png + " --depth " + shellQuote((dir / "broken.png").string()) + out, "damaged PNG");
  test::writeText(dir / "cam.json", R"({"fx": 285.15, "fy": 285.15, "cx": 160, "cy": 120})");
  expectOneLineExit2(png + " --camera " + shellQuote((dir / "cam.json").string()) + out, "missing key \"depth_scale\"");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace ccvfh
