// ccvfh-eval segmentation on ccvfh-segment's output for a generated scene with known truth.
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

TEST(EvalSegmentationCli, ScoresASegmentedSyntheticScene) {
  ScratchDir dir;
  const auto scene = test::defaultScene();
  io::saveCloud(dir / "scene.pcd", *scene.cloud);
  pcl::PointCloud<pcl::Label> truth;
  truth.width = scene.cloud->width;
  truth.height = scene.cloud->height;
  for (auto l : scene.truth) { pcl::Label x; x.label = l; truth.push_back(x); }
  truth.width = scene.cloud->width;
  truth.height = scene.cloud->height;
  io::saveLabels(dir / "truth.pcd", truth);
  auto r = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) + " --output " + shellQuote((dir / "seg").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string pair = " --truth " + shellQuote((dir / "truth.pcd").string()) + " --labels " +
                           shellQuote((dir / "seg/labels.pcd").string());
  r = runTool("ccvfh-eval", "segmentation" + pair + pair + " --output " + shellQuote((dir / "m.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::readText(dir / "m.json"));
  ASSERT_EQ(j["scenes"].size(), 2u);
  EXPECT_EQ(j["overall"]["objects"], 6);
  EXPECT_DOUBLE_EQ(j["overall"]["f1"].get<double>(), 1.0);
  EXPECT_FALSE(j.contains("groups"));
  const auto& m = j["scenes"][0]["matches"];
  ASSERT_EQ(m.size(), 3u);
  for (const auto& x : m) {
    EXPECT_TRUE(x["truth_object"].is_number());
    EXPECT_GT(x["iou"].get<double>(), 0.8);
  }
}

TEST(EvalSegmentationCli, MismatchedCountsAndSizesAreExit2) {
  ScratchDir dir;
  pcl::PointCloud<pcl::Label> a, b;
  a.resize(4); b.resize(6);
  a.width = 4; a.height = 1; b.width = 6; b.height = 1;
  io::saveLabels(dir / "a.pcd", a);
  io::saveLabels(dir / "b.pcd", b);
  auto r = runTool("ccvfh-eval", "segmentation --truth " + shellQuote((dir / "a.pcd").string()) + " --labels " +
                                     shellQuote((dir / "b.pcd").string()) + " --output " + shellQuote((dir / "m.json").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("b.pcd"), std::string::npos) << r.err;
  r = runTool("ccvfh-eval", "segmentation --truth " + shellQuote((dir / "a.pcd").string()) + " --truth " +
                                shellQuote((dir / "a.pcd").string()) + " --labels " + shellQuote((dir / "a.pcd").string()) +
                                " --output " + shellQuote((dir / "m.json").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.json"));
}

TEST(EvalSegmentationCli, GroupsGivePerGroupFiguresAndABadGroupsFileIsExit2) {
  ScratchDir dir;
  pcl::PointCloud<pcl::Label> truth, ours;
  truth.resize(3); ours.resize(3);
  truth.width = ours.width = 3; truth.height = ours.height = 1;
  truth[0].label = 1; truth[1].label = truth[2].label = 21;
  ours[0].label = 0; ours[1].label = ours[2].label = 1;
  io::saveLabels(dir / "scene7.pcd", truth);
  io::saveLabels(dir / "ours.pcd", ours);
  test::writeText(dir / "groups.txt", "seven 7 7\nother 0 6\n");
  const std::string pair = " --truth " + shellQuote((dir / "scene7.pcd").string()) + " --labels " +
                           shellQuote((dir / "ours.pcd").string());
  auto r = runTool("ccvfh-eval", "segmentation" + pair + " --groups " + shellQuote((dir / "groups.txt").string()) +
                                     " --output " + shellQuote((dir / "m.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::readText(dir / "m.json"));
  ASSERT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["groups"][0]["scenes"], 1);
  EXPECT_DOUBLE_EQ(j["groups"][0]["f1"].get<double>(), 1.0);
  EXPECT_EQ(j["groups"][1]["scenes"], 0);
  EXPECT_NE(r.err.find("seven"), std::string::npos) << r.err;  // the per-group line
  test::writeText(dir / "bad.txt", "seven seven\n");
  r = runTool("ccvfh-eval", "segmentation" + pair + " --groups " + shellQuote((dir / "bad.txt").string()) +
                                " --output " + shellQuote((dir / "m2.json").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m2.json"));
}

}  // namespace
}  // namespace ccvfh
