// scripts/scenes-table.sh on a few real Washington RGB-D Scenes frames (read from
// ../shared/data/real; skipped, saying so, without it).
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    out.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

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

  // Every segment of the test frames, end to end: each row's predictions.csv holds every one of
  // them, and its metrics.json counts every labelled box of those frames.
  std::size_t test_segments = 0;
  for (int n : {35, 36, 39, 40})
    test_segments += lines(test::readText(dir / "out" / "segments" / (std::to_string(n) + ".truth.csv"))).size() - 1;
  for (const char* row : {"end-to-end", "end-to-end-open"}) {
    SCOPED_TRACE(row);
    const fs::path e2e = dir / "out" / "color-cvfh" / row;
    const auto rows = lines(test::readText(e2e / "predictions.csv"));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0], "id,predicted,score");
    EXPECT_EQ(rows.size() - 1, test_segments);
    const auto m = nlohmann::json::parse(test::readText(e2e / "metrics.json"));
    EXPECT_EQ(m["format"], "ccvfh-end-to-end/1");
    EXPECT_EQ(m["segments"]["total"].get<std::size_t>(), test_segments);
    EXPECT_EQ(m["overall"]["labelled"], det["overall"]["labelled"]);
    EXPECT_GT(m["segments"]["unknown"].get<int>(), 0);
    EXPECT_FALSE(m["curve"].empty());
    EXPECT_TRUE(fs::exists(dir / "out" / "color-cvfh" / "cv" / row / "metrics.json"));
  }

  // The objects' own model, trained with the default threshold, calls the training frames'
  // background unknown: every segment of frame 31 that matches no labelled box is predicted
  // unknown (the window blinds and the sill, its two largest segments before step 6 of
  // docs/segment.md dropped what goes on below the table top, are no longer among them).
  const std::string tools = shellQuote(CCVFH_TOOL_DIR);
  const fs::path out = dir / "out";
  const std::string classify =
      tools + "/ccvfh-dataset -q relabel " + shellQuote((out / "color-cvfh" / "segments.csv").string()) + " --truth " +
      shellQuote((out / "segments" / "31.truth.csv").string()) + " --unmatched-label unknown --output " +
      shellQuote((dir / "frame31.csv").string()) + " && " + tools + "/ccvfh-eval -q classify --model " +
      shellQuote((out / "color-cvfh" / "model.yml").string()) + " " + shellQuote((dir / "frame31.csv").string()) +
      " --output " + shellQuote((dir / "frame31").string());
  ASSERT_EQ(std::system(classify.c_str()), 0);
  const auto rows31 = lines(test::readText(dir / "frame31" / "predictions.csv"));
  ASSERT_FALSE(rows31.empty());
  EXPECT_EQ(rows31[0], "id,label,predicted,score,svm_class");
  std::size_t unmatched = 0;
  for (std::size_t i = 1; i < rows31.size(); ++i) {
    // id,label,predicted,score,svm_class: the id (a path) may hold anything but the last four fields.
    std::vector<std::string> field;
    std::string rest = rows31[i];
    for (int k = 0; k < 4; ++k) {
      const std::size_t comma = rest.rfind(',');
      ASSERT_NE(comma, std::string::npos) << rows31[i];
      field.insert(field.begin(), rest.substr(comma + 1));
      rest.resize(comma);
    }
    if (field[0] != "unknown") continue;
    ++unmatched;
    EXPECT_EQ(field[1], "unknown") << rows31[i];
  }
  EXPECT_GT(unmatched, 0u);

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
