// Runs the real ccvfh-segment on generated scenes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/cloud_io.hpp"
#include "lib/segment/synthetic_scene.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

TEST(SegmentCli, WritesObjectsLabelsJsonAndOverlay) {
  ScratchDir dir;
  const auto scene = test::defaultScene();
  io::saveCloud(dir / "scene.pcd", *scene.cloud);
  const std::string scene_arg = shellQuote((dir / "scene.pcd").string());
  const auto r = runTool("ccvfh-segment", scene_arg + " --output " + shellQuote((dir / "out").string()) +
                                              " --overlay " + shellQuote((dir / "overlay.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::readText(dir / "out/segments.json"));
  EXPECT_EQ(j["tool"].get<std::string>().rfind("ccvfh-segment ", 0), 0u);
  EXPECT_EQ(j["input"]["path"], (dir / "scene.pcd").string());
  EXPECT_EQ(j["input"]["width"], 320);
  EXPECT_EQ(j["input"]["height"], 240);
  EXPECT_EQ(j["method"], "organized");
  EXPECT_EQ(j["parameters"]["seed"], 0);
  ASSERT_TRUE(j["plane"].is_object());
  EXPECT_GT(j["plane"]["coefficients"][3].get<double>(), 0.0);
  ASSERT_EQ(j["objects"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& o = j["objects"][k];
    EXPECT_EQ(o["id"], k + 1);
    const io::LoadedCloud obj = io::loadCloud(dir / "out" / o["file"].get<std::string>());
    // An organised scene gives organised objects: the pixel box, NaN where not this object.
    EXPECT_EQ(obj.finite_points, o["points"].get<std::size_t>());
    ASSERT_EQ(o["pixel_box"].size(), 4u);
    EXPECT_EQ(obj.cloud->width, o["pixel_box"][2]);
    EXPECT_EQ(obj.cloud->height, o["pixel_box"][3]);
    EXPECT_GT(obj.cloud->height, 1u);
    EXPECT_EQ(o["principal_axes"].size(), 3u);
  }
  const io::LabelImage labels = io::loadLabels(dir / "out/labels.pcd");
  EXPECT_EQ(labels.width, 320u);
  EXPECT_EQ(labels.height, 240u);
  std::size_t labelled = 0;
  for (auto l : labels.labels) labelled += l != 0;
  EXPECT_EQ(labelled, j["objects"][0]["points"].get<std::size_t>() + j["objects"][1]["points"].get<std::size_t>() +
                          j["objects"][2]["points"].get<std::size_t>());
  EXPECT_TRUE(std::filesystem::file_size(dir / "overlay.png") > 100);
}

TEST(SegmentCli, SameSeedGivesByteIdenticalOutputs) {
  ScratchDir dir;
  io::saveCloud(dir / "scene.pcd", *test::defaultScene().cloud);
  for (const char* method : {"organized", "ransac-euclidean"}) {
    for (const char* out : {"a", "b"}) {
      const auto r = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) + " --seed 5 --method " +
                                                  method + " --output " + shellQuote((dir / out).string()));
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    for (const char* f : {"segments.json", "labels.pcd", "object_001.pcd", "object_003.pcd"})
      EXPECT_EQ(test::readText(dir / "a" / f), test::readText(dir / "b" / f)) << method << " " << f;
  }
}

TEST(SegmentCli, EmptyTableIsASuccessWithAWarning) {
  ScratchDir dir;
  io::saveCloud(dir / "scene.pcd", *test::renderScene(160, 120, {}, {}, 0.001f).cloud);
  const auto r = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) + " --min-plane-inliers 1000 --output " +
                                              shellQuote((dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no object"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(test::readText(dir / "out/segments.json"));
  EXPECT_TRUE(j["objects"].empty());
}

// A cropped clutter scene whose floor, seen beyond the table's edge, is the largest plane (seed 1,
// scene 5): the table top and its edge, left above the floor, stand on nothing, so the table is the
// support (its plane as the scene's JSON gives it) and the floor follows it in `planes`.
TEST(SegmentCli, TheTableIsTheSupportWhereTheFloorBeyondItsEdgeIsTheLargestPlane) {
  ScratchDir dir;
  ASSERT_EQ(runTool("ccvfh-synth", "-q scenes --clutter cropped --count 1 --first-index 5 --seed 1 --output " +
                                       shellQuote((dir / "scenes").string()))
                .exit_code,
            0);
  const auto r = runTool("ccvfh-segment", shellQuote((dir / "scenes/scene_005.pcd").string()) + " --output " +
                                              shellQuote((dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto truth = nlohmann::json::parse(test::readText(dir / "scenes/scene_005.json"));
  const auto j = nlohmann::json::parse(test::readText(dir / "out/segments.json"));
  ASSERT_EQ(j["planes"].size(), 2u);
  const auto& table = truth["table"]["plane_camera"];
  const auto& support = j["plane"]["coefficients"];
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(double(support[k]), double(table[k]), 0.01) << "coefficient " << k;
  // The floor lies 75 cm under the table: its plane is farther from the camera by as much, tilted.
  EXPECT_GT(double(j["planes"][1]["coefficients"][3]) - double(table[3]), 0.6);
  EXPECT_GE(j["objects"].size(), 3u);
}

TEST(SegmentCli, NoFinitePointIsExit2WithOneLine) {
  ScratchDir dir;
  io::Cloud c;
  c.width = 8; c.height = 4;
  c.resize(32);
  for (auto& p : c) p.x = p.y = p.z = NAN;
  io::saveCloud(dir / "nan.pcd", c);
  const auto r = runTool("ccvfh-segment", shellQuote((dir / "nan.pcd").string()) + " --output " +
                                              shellQuote((dir / "out").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nan.pcd"), std::string::npos);
  EXPECT_NE(r.err.find("no finite point"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "out/segments.json"));
}

TEST(SegmentCli, BadOptionIsExit2) {
  ScratchDir dir;
  io::saveCloud(dir / "scene.pcd", *test::defaultScene().cloud);
  const auto r = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) +
                                              " --cluster-tolerance -1 --output " + shellQuote((dir / "out").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--cluster-tolerance"), std::string::npos);
}

TEST(SegmentCli, RegionOfInterestTakesThreeNumbersAndLimitsTheObjects) {
  ScratchDir dir;
  io::saveCloud(dir / "scene.pcd", *test::defaultScene().cloud);
  // The default scene's nearest object (the cylinder, 0.75 m along the table) is kept, the others
  // are farther than 1.15 m from the camera.
  auto r = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) + " --roi-min -3 -3 0.3 --roi-max 3 3 1.15" +
                                        " --plane-distance 0.01 --min-height 0.005 --output " +
                                        shellQuote((dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::readText(dir / "out/segments.json"));
  EXPECT_EQ(j["parameters"]["roi_max"], nlohmann::json({3, 3, 1.15}));
  EXPECT_DOUBLE_EQ(j["parameters"]["plane_distance"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(j["parameters"]["min_height"].get<double>(), 0.005);
  EXPECT_LT(j["objects"].size(), 3u);
  for (const auto& o : j["objects"]) EXPECT_LE(o["bbox_max"][2].get<double>(), 1.15);
  r = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) + " --output " +
                                   shellQuote((dir / "out2").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto d = nlohmann::json::parse(test::readText(dir / "out2/segments.json"));
  EXPECT_DOUBLE_EQ(d["parameters"]["plane_distance"].get<double>(), 0.008);  // the organised default
}

TEST(SegmentCli, UnorganisedSceneWithOverlay) {
  ScratchDir dir;
  const auto scene = test::defaultScene();
  io::Cloud flat;
  for (const auto& p : *scene.cloud)
    if (std::isfinite(p.z)) flat.push_back(p);
  flat.width = static_cast<std::uint32_t>(flat.size());
  flat.height = 1;
  io::saveCloud(dir / "flat.pcd", flat);
  const auto r = runTool("ccvfh-segment", shellQuote((dir / "flat.pcd").string()) + " --output " +
                                              shellQuote((dir / "out").string()) + " --overlay " +
                                              shellQuote((dir / "o.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::readText(dir / "out/segments.json"));
  EXPECT_EQ(j["method_used"], "organized");  // on the pixel grid its points lie on
  ASSERT_EQ(j["objects"].size(), 3u);
  EXPECT_TRUE(j["objects"][0]["pixel_box"].is_null());
  const io::LoadedCloud obj = io::loadCloud(dir / "out/object_001.pcd");
  EXPECT_EQ(obj.cloud->height, 1u);
  EXPECT_EQ(obj.cloud->size(), j["objects"][0]["points"].get<std::size_t>());
  EXPECT_TRUE(std::filesystem::exists(dir / "o.png"));
}

}  // namespace
}  // namespace ccvfh
