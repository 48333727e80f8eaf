// scripts/table1.sh runs unchanged on a Washington-layout folder a user gives it: a small
// synthetic one, and one that holds the real sample of the release; scripts/table2.sh on a
// user's training folder and scenes folder.
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

int sh(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128;
}

void writeManifest(const fs::path& p, const std::string& categories, int per_category, int train) {
  test::writeText(p, R"({"manifest_version": 1, "name": "user-set", "kind": "washington-objects", "source": "real",
    "description": "a user's folder", "videos": [1, 2, 4], "categories": [)" + categories + R"(],
    "selection": {"per_category": )" + std::to_string(per_category) + R"(, "rule": "evenly-spaced"},
    "split": {"train_per_category": )" + std::to_string(train) + R"(, "test_per_category": )" +
                         std::to_string(per_category - train) + R"(, "seed": 5}})");
}

// Runs scripts/SCRIPT with ARGS as a user would (the built tools, 2-fold cross-validation for
// tiny sets), its output in dir/log.
int runScript(const ScratchDir& dir, const std::string& script, const std::vector<fs::path>& args) {
  std::string cmd = "BIN=" + shellQuote(CCVFH_TOOL_DIR) + " TRAIN_ARGS='--folds 2' JOBS=2 " +
                    shellQuote(std::string(CCVFH_SOURCE_DIR) + "/scripts/" + script);
  for (const fs::path& a : args) cmd += " " + shellQuote(a.string());
  return sh(cmd + " >" + shellQuote((dir / "log").string()) + " 2>&1");
}

int runTable1(const ScratchDir& dir, const fs::path& data, const fs::path& manifest) {
  return runScript(dir, "table1.sh", {data, dir / "out", manifest});
}

TEST(PipelineScripts, Table1RunsOnAUsersWashingtonFolder) {
  ScratchDir dir;
  ASSERT_EQ(test::runTool("ccvfh-synth", "-q objects --frames-per-video 2 --instances 1 --seed 3 --output " +
                                             shellQuote((dir / "data").string())).exit_code, 0);
  writeManifest(dir / "m.json", R"({"name": "apple"}, {"name": "tomato"}, {"name": "lime"}, {"name": "orange"},
    {"name": "cereal_box"}, {"name": "food_box"})", 6, 4);
  ASSERT_EQ(runTable1(dir, dir / "data", dir / "m.json"), 0) << test::readText(dir / "log");
  const std::string table = test::readText(dir / "out" / "comparison" / "comparison.md");
  EXPECT_NE(table.find("Apple vs. all"), std::string::npos) << table;
  EXPECT_NE(table.find("Paper CVFH Recall"), std::string::npos);
  // Resumable: a second run redoes nothing.
  ASSERT_EQ(runTable1(dir, dir / "data", dir / "m.json"), 0) << test::readText(dir / "log");
  EXPECT_EQ(test::readText(dir / "log").find("run  describe"), std::string::npos) << test::readText(dir / "log");
}

TEST(PipelineScripts, Table1RunsOnTheRealWashingtonSample) {
  CCVFH_REQUIRE_REAL_DATA(banana, "wrgbd-sample/banana_1_1_1.pcd");
  ScratchDir dir;
  ASSERT_EQ(test::runTool("ccvfh-synth", "-q objects --categories apple --frames-per-video 2 --instances 1 --output " +
                                             shellQuote((dir / "data").string())).exit_code, 0);
  // The real frame under several frame numbers: the release's names, format and traps.
  const fs::path folder = dir / "data" / "rgbd-dataset" / "banana" / "banana_1";
  fs::create_directories(folder);
  for (int f = 1; f <= 6; ++f) fs::copy_file(banana, folder / ("banana_1_1_" + std::to_string(f) + ".pcd"));
  writeManifest(dir / "m.json", R"({"name": "apple"}, {"name": "banana"})", 6, 4);
  ASSERT_EQ(runTable1(dir, dir / "data", dir / "m.json"), 0) << test::readText(dir / "log");
  const std::string csv = test::readText(dir / "out" / "color-cvfh" / "features.csv");
  EXPECT_NE(csv.find(",banana,"), std::string::npos);
  EXPECT_NE(test::readText(dir / "out" / "comparison" / "comparison.md").find("vs. all"), std::string::npos);
}

int runTable2(const ScratchDir& dir) { return runScript(dir, "table2.sh", {dir / "my captures", dir / "my scenes", dir / "out"}); }

TEST(PipelineScripts, Table2RunsOnAUsersCapturesAndScenes) {
  ScratchDir dir;
  // Folder names with spaces, and a file in the scenes folder that is not a scene.
  ASSERT_EQ(test::runTool("ccvfh-synth", "-q objects --set table2 --frames-per-video 2 --instances 1 --output " +
                                             shellQuote((dir / "my captures").string())).exit_code, 0);
  ASSERT_EQ(test::runTool("ccvfh-synth", "-q scenes --count 3 --seed 4 --output " + shellQuote((dir / "my scenes").string()))
                .exit_code, 0);
  test::writeText(dir / "my scenes" / "notes.txt", "captured on Tuesday\n");
  ASSERT_EQ(runTable2(dir), 0) << test::readText(dir / "log");
  const std::string table = test::readText(dir / "out" / "comparison" / "comparison.md");
  for (const char* row : {"Bottle0 vs. all", "Cup vs. all", "Ball vs. all", "Paper CVFH Recall"})
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  const std::string metrics = test::readText(dir / "out" / "color-cvfh" / "eval" / "metrics.json");
  EXPECT_NE(metrics.find("\"samples\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "segmentation.json"));
  // Resumable: a second run redoes nothing.
  ASSERT_EQ(runTable2(dir), 0) << test::readText(dir / "log");
  EXPECT_EQ(test::readText(dir / "log").find("run  "), std::string::npos) << test::readText(dir / "log");
}

// Issue 14's study (docs/scenes.md) on a tiny set: every row ends in the one comparison table.
TEST(PipelineScripts, Table2StudyRunsEveryRow) {
  ScratchDir dir;
  ASSERT_EQ(test::runTool("ccvfh-synth", "-q objects --set table2 --frames-per-video 2 --instances 1 --output " +
                                             shellQuote((dir / "captures").string())).exit_code, 0);
  ASSERT_EQ(test::runTool("ccvfh-synth", "-q scenes --count 12 --seed 6 --output " + shellQuote((dir / "scenes").string()))
                .exit_code, 0);
  ASSERT_EQ(runScript(dir, "table2-study.sh", {dir / "captures", dir / "scenes", dir / "out"}), 0) << test::readText(dir / "log");
  const std::string table = test::readText(dir / "out" / "comparison" / "comparison.md");
  for (const char* column : {"color-cvfh F1-score", "colour-only F1-score", "color-cvfh-views2 F1-score",
                             "scene-trained-odd-scenes F1-score"})
    EXPECT_NE(table.find(column), std::string::npos) << column << "\n" << table;
}

}  // namespace
}  // namespace ccvfh
