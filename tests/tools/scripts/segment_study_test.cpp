// scripts/segment-study.sh on one scene of each clutter group: every method scored per group,
// one table per group, resumable, and scenes taken from a folder.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

int runStudy(const ScratchDir& dir, const std::string& env, const fs::path& out, const std::string& log) {
  const std::string cmd = "BIN=" + shellQuote(CCVFH_TOOL_DIR) + " JOBS=2 " + env + " " +
                          shellQuote(std::string(CCVFH_SOURCE_DIR) + "/scripts/segment-study.sh") + " " +
                          shellQuote(out.string()) + " >" + shellQuote((dir / log).string()) + " 2>&1";
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128;
}

TEST(SegmentStudy, ScoresEveryMethodOnEveryClutterGroup) {
  ScratchDir dir;
  const fs::path out = dir / "study";
  ASSERT_EQ(runStudy(dir, "COUNT=1 SEED=3", out, "log"), 0) << test::readText(dir / "log");
  EXPECT_EQ(test::readText(out / "groups.txt"),
            "stacked 0 0\ntouching 1 1\nthin 2 2\nheaps 3 3\nbackground 4 4\ncropped 5 5\nhollow 6 6\n");
  const std::string study = test::readText(out / "study.md");
  const bool open3d = study.find("Open3D: skipped") == std::string::npos;
  for (const char* m : {"ours", "tutorial", "open3d"}) {
    if (std::string(m) == "open3d" && !open3d) continue;
    const auto j = nlohmann::json::parse(test::readText(out / (std::string(m) + ".metrics.json")));
    ASSERT_EQ(j["groups"].size(), 7u) << m;
    for (const auto& g : j["groups"]) {
      EXPECT_EQ(g["scenes"], 1) << m << " " << g["name"];
      EXPECT_GE(g["objects"].get<int>(), 2) << m << " " << g["name"];
    }
  }
  for (const char* g : {"## stacked", "## touching", "## thin", "## heaps", "## background", "## cropped", "## hollow",
                        "| ccvfh-segment (organized) |", "| PCL tutorial (ransac-euclidean) |", "ours - better baseline"})
    EXPECT_NE(study.find(g), std::string::npos) << g << "\n" << study;
  EXPECT_EQ(study.find("| Open3D segment_plane + cluster_dbscan |") != std::string::npos, open3d) << study;
  if (!open3d) {
    EXPECT_NE(test::readText(dir / "log").find("Open3D skipped"), std::string::npos);
  }

  // Resumable: a second run redoes nothing and writes the same tables.
  ASSERT_EQ(runStudy(dir, "COUNT=1 SEED=3", out, "log2"), 0) << test::readText(dir / "log2");
  const std::string log2 = test::readText(dir / "log2");
  EXPECT_EQ(log2.find("run  "), std::string::npos) << log2;
  EXPECT_EQ(test::readText(out / "study.md"), study);

  // Scenes from a folder: the same scenes give the same scores.
  ASSERT_EQ(runStudy(dir, "CLUTTER_GROUPS=heaps,stacked SCENES=" + shellQuote((out / "scenes").string()), dir / "again", "log3"), 0)
      << test::readText(dir / "log3");
  EXPECT_EQ(test::readText(dir / "again" / "groups.txt"), "heaps 3 3\nstacked 0 0\n");
  const auto a = nlohmann::json::parse(test::readText(out / "ours.metrics.json"));
  const auto b = nlohmann::json::parse(test::readText(dir / "again" / "ours.metrics.json"));
  EXPECT_EQ(a["groups"][3]["f1"], b["groups"][0]["f1"]);
  EXPECT_EQ(a["groups"][0]["f1"], b["groups"][1]["f1"]);
}

TEST(SegmentStudy, BadSettingsGiveOneLineAndExitTwo) {
  ScratchDir dir;
  for (const std::string env : {"COUNT=0", "COUNT=x", "CLUTTER_GROUPS=piles COUNT=1", "SCENES=/nonexistent COUNT=1"}) {
    EXPECT_EQ(runStudy(dir, env, dir / "o", "log"), 2) << env << ": " << test::readText(dir / "log");
    const std::string log = test::readText(dir / "log");
    EXPECT_NE(log.find("error"), std::string::npos) << env << ": " << log;
  }
}

}  // namespace
}  // namespace ccvfh
