// scripts/scenes-table.sh on a few real Washington RGB-D Scenes frames (read from
// ../shared/data/real; skipped, saying so, without it).
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

int runScenesTable(const ScratchDir& dir, const fs::path& frames, const fs::path& mat) {
  const std::string cmd = "BIN=" + shellQuote(CCVFH_TOOL_DIR) + " TRAIN_ARGS='--folds 2' JOBS=2 CV_BLOCK=2 SIZE_WEIGHT=10 " +
                          "TRAIN_FRAMES=31-34 TEST_FRAMES=35-40 " +
                          shellQuote(std::string(CCVFH_SOURCE_DIR) + "/scripts/scenes-table.sh") + " " +
                          shellQuote(frames.string()) + " " + shellQuote(mat.string()) + " " +
                          shellQuote((dir / "out").string()) + " >" + shellQuote((dir / "log").string()) + " 2>&1";
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128;
}

TEST(ScenesTable, RunsOnRealWashingtonScenesFrames) {
  CCVFH_REQUIRE_REAL_DATA(mat, "wrgbd-scenes/table_1.mat");
  CCVFH_REQUIRE_REAL_DATA(real_frames, "wrgbd-scenes/table_1");
  ScratchDir dir;
  // Eight frames: the four training frames each show bowl, caps, cereal box, flashlight and soda can,
  // so every fold of the cross-validation has each class at least twice (frames 37-38 are left out:
  // their coffee mug would be a class too small to train on). The folder's name has a space.
  const fs::path frames = dir / "my frames";
  fs::create_directories(frames);
  for (int n : {31, 32, 33, 34, 35, 36, 39, 40})
    for (const char* suffix : {".png", "_depth.png"}) {
      const std::string name = "table_1_" + std::to_string(n) + suffix;
      fs::copy_file(real_frames / name, frames / name);
    }
  ASSERT_EQ(runScenesTable(dir, frames, mat), 0) << test::readText(dir / "log");
  // SIZE_WEIGHT adds color-cvfh-size, its extents weighed so in every training.
  for (const char* d : {"cvfh", "color-cvfh", "color-cvfh-size"}) {
    const auto m = nlohmann::json::parse(test::readText(dir / "out" / d / "eval" / "metrics.json"));
    EXPECT_EQ(m["format"], "ccvfh-metrics/1") << d;
    EXPECT_GT(m["samples"].get<int>(), 0) << d;
    EXPECT_TRUE(fs::exists(dir / "out" / d / "eval" / "confusion.png"));
    EXPECT_TRUE(fs::exists(dir / "out" / d / "cv" / "eval" / "metrics.json"));
  }
  EXPECT_NE(test::readText(dir / "out" / "color-cvfh-size" / "model.yml.step").find("--folds 2 --column-weights 500:502=10"),
            std::string::npos);
  EXPECT_EQ(test::readText(dir / "out" / "color-cvfh" / "model.yml.step").find("column-weights"), std::string::npos);
  const std::string table = test::readText(dir / "out" / "comparison" / "comparison.md");
  EXPECT_NE(table.find("vs. all"), std::string::npos) << table;
  const auto det = nlohmann::json::parse(test::readText(dir / "out" / "detection.json"));
  EXPECT_EQ(det["frames"], 4);
  EXPECT_GT(det["overall"]["labelled"].get<int>(), 0);
  EXPECT_GE(det["overall"]["recall"].get<double>(), 0.0);
  EXPECT_LE(det["overall"]["recall"].get<double>(), 1.0);
  EXPECT_TRUE(det["categories"].contains("cereal_box"));
  EXPECT_TRUE(fs::exists(dir / "out" / "overlay-frame39.png"));
  // Resumable: a second run redoes nothing.
  ASSERT_EQ(runScenesTable(dir, frames, mat), 0) << test::readText(dir / "log");
  EXPECT_EQ(test::readText(dir / "log").find("run  "), std::string::npos) << test::readText(dir / "log");
}

TEST(ScenesTable, BadArgumentsAreOneLineAndExit2) {
  ScratchDir dir;
  fs::create_directories(dir / "empty");
  test::writeText(dir / "x.mat", "x");
  const std::string script = shellQuote(std::string(CCVFH_SOURCE_DIR) + "/scripts/scenes-table.sh");
  const std::string cmd = "BIN=" + shellQuote(CCVFH_TOOL_DIR) + " " + script + " " + shellQuote((dir / "empty").string()) +
                          " " + shellQuote((dir / "x.mat").string()) + " " + shellQuote((dir / "out").string()) +
                          " 2>" + shellQuote((dir / "err").string());
  const int s = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(s), 2);
  EXPECT_NE(test::readText(dir / "err").find("no <place>_<video>_<N>.png frames"), std::string::npos)
      << test::readText(dir / "err");
}

}  // namespace
}  // namespace ccvfh
