// ccvfh-segment with many scenes in one call: one folder per scene, the same bytes for any
// --jobs and as one call per scene; bad scenes skipped (exit 3) or, with --strict, exit 2.
#include <gtest/gtest.h>

#include "io/cloud_io.hpp"
#include "lib/segment/synthetic_scene.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

// Three scenes: the default one, one with a stacked box, one with two cylinders.
std::string writeScenes(const ScratchDir& dir) {
  fs::create_directories(dir / "in");
  io::saveCloud(dir / "in" / "a.pcd", *test::defaultScene().cloud);
  io::saveCloud(dir / "in" / "b.pcd",
                *test::renderScene(320, 240, {{0.0f, 1.1f, 0.08f, 0.06f, 0.10f, 0.0f, 200, 40, 40},
                                              {0.0f, 1.1f, 0.05f, 0.04f, 0.06f, 0.10f, 40, 200, 40}}, {}).cloud);
  io::saveCloud(dir / "in" / "c.pcd", *test::renderScene(320, 240, {}, {{-0.15f, 1.0f, 0.04f, 0.12f, 30, 30, 220},
                                                                        {0.15f, 1.2f, 0.05f, 0.10f, 220, 220, 30}}).cloud);
  std::string args;
  for (const char* s : {"a", "b", "c"}) args += shellQuote((dir / "in" / (std::string(s) + ".pcd")).string()) + " ";
  return args;
}

std::string allBytes(const fs::path& dir) {
  std::string s;
  for (const char* scene : {"a", "b", "c"})
    for (const char* f : {"segments.json", "labels.pcd", "object_001.pcd", "overlay.png"})
      s += test::readText(dir / scene / f);
  return s;
}

TEST(SegmentBatchCli, OneFolderPerSceneAndTheSameBytesForAnyJobsAndAsSingleCalls) {
  ScratchDir dir;
  const std::string scenes = writeScenes(dir);
  for (const char* jobs : {"1", "2"}) {
    const auto r = runTool("ccvfh-segment", scenes + "--jobs " + jobs + " --overlay overlay.png --output " +
                                                shellQuote((dir / (std::string("out") + jobs)).string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("segmented 3 of 3 scene(s) (0 failed)"), std::string::npos) << r.err;
  }
  EXPECT_EQ(allBytes(dir / "out1"), allBytes(dir / "out2"));
  for (const char* s : {"a", "b", "c"}) {
    const fs::path scene = dir / "in" / (std::string(s) + ".pcd");
    const auto r = runTool("ccvfh-segment", shellQuote(scene.string()) + " --overlay " +
                                                shellQuote((dir / "single" / s / "overlay.png").string()) + " --output " +
                                                shellQuote((dir / "single" / s).string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(allBytes(dir / "out1"), allBytes(dir / "single"));
}

TEST(SegmentBatchCli, BadScenesAreSkippedOrStrictAndSameNamesAreRefused) {
  ScratchDir dir;
  const std::string scenes = writeScenes(dir);
  test::writeText(dir / "in" / "broken.pcd", "not a point cloud");
  const std::string broken = shellQuote((dir / "in" / "broken.pcd").string()) + " ";
  const auto skip = runTool("ccvfh-segment", scenes + broken + "--output " + shellQuote((dir / "out").string()));
  EXPECT_EQ(skip.exit_code, 3) << skip.err;
  EXPECT_NE(skip.err.find("skipped " + (dir / "in" / "broken.pcd").string()), std::string::npos) << skip.err;
  EXPECT_NE(skip.err.find("segmented 3 of 4 scene(s) (1 failed)"), std::string::npos) << skip.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "c" / "segments.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "broken"));

  const auto strict = runTool("ccvfh-segment", broken + scenes + "--strict --output " + shellQuote((dir / "s").string()));
  EXPECT_EQ(strict.exit_code, 2) << strict.err;
  EXPECT_NE(strict.err.find("broken.pcd"), std::string::npos) << strict.err;

  fs::create_directories(dir / "other");
  fs::copy_file(dir / "in" / "a.pcd", dir / "other" / "a.pcd");
  const auto same = runTool("ccvfh-segment", scenes + shellQuote((dir / "other" / "a.pcd").string()) + " --output " +
                                                 shellQuote((dir / "t").string()));
  EXPECT_EQ(same.exit_code, 2) << same.err;
  EXPECT_NE(same.err.find("has the same name as"), std::string::npos) << same.err;
  EXPECT_FALSE(fs::exists(dir / "t"));
}

}  // namespace
}  // namespace ccvfh
