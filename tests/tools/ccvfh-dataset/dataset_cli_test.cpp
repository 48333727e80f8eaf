// Makefile.datasets' download logic against a local mirror: a folder of small tar files in
// the real release's layout, made here (these machines reach no dataset host).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

const char* kCloud =
    "# .PCD v.7 - Point Cloud Data file format\nFIELDS x y z rgb imX imY\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
    "COUNT 1 1 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0.01 0.8 0.02 1.0618e-38 330 230\n";

int sh(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128;
}

std::string sha256(const fs::path& p) {
  const fs::path out = p.string() + ".sha";
  sh("sha256sum " + shellQuote(p.string()) + " | cut -d' ' -f1 > " + shellQuote(out.string()));
  std::string s = test::readText(out);
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// Makes mirror/<instance>.tar holding <instance>/<instance>_<video>_<frame>.pcd, as the release does,
// or with `crops` the cropped release's four files per frame (their content is not read here).
void makeTar(const fs::path& mirror, const std::string& instance, int clouds, bool crops = false) {
  const fs::path src = mirror / "src" / instance;
  fs::create_directories(src);
  for (int i = 1; i <= clouds; ++i) {
    const std::string frame = instance + "_1_" + std::to_string(i);
    if (!crops) test::writeText(src / (frame + ".pcd"), kCloud);
    else
      for (const char* suffix : {"_crop.png", "_depthcrop.png", "_maskcrop.png", "_loc.txt"}) test::writeText(src / (frame + suffix), "x");
  }
  if (crops) test::writeText(src / (instance + "_1_1.pcd"), kCloud);  // a stray file of another release stays out
  ASSERT_EQ(sh("tar -cf " + shellQuote((mirror / (instance + ".tar")).string()) + " -C " +
               shellQuote((mirror / "src").string()) + " " + instance),
            0);
}

std::string makeCommand(const ScratchDir& dir, bool crops = false) {
  return std::string("make -s -C ") + shellQuote(CCVFH_SOURCE_DIR) + " -f Makefile.datasets " +
         (crops ? "wrgbd-table1-crops WRGBD_CROPS_MIRROR=" : "wrgbd-table1 WRGBD_MIRROR=") + shellQuote((dir / "mirror").string()) +
         " DATA=" + shellQuote((dir / "data").string()) + " MANIFESTS=" + shellQuote((dir / "manifests").string()) +
         " BIN=" + shellQuote(CCVFH_TOOL_DIR) + " 2>" + shellQuote((dir / "make.err").string());
}

void writeManifest(const ScratchDir& dir, const std::string& apple_sha, const std::string& lime_bytes,
                   const std::string& file = "wrgbd-table1.json") {
  fs::create_directories(dir / "manifests");
  test::writeText(dir / "manifests" / file, R"({
  "manifest_version": 1, "name": "wrgbd-test", "kind": "washington-objects", "source": "real",
  "description": "two-instance mirror test", "archive_base_url": "https://example.invalid/none",
  "videos": [1, 2, 4],
  "categories": [
    {"name": "apple", "instances": [{"name": "apple_1", "archive": "apple_1.tar", "bytes": null, "sha256": ")" +
                                                                    apple_sha + R"("}]},
    {"name": "lime", "instances": [{"name": "lime_1", "archive": "lime_1.tar", "bytes": )" +
                                                                    lime_bytes + R"(, "sha256": null}]}],
  "selection": {"per_category": 2, "rule": "evenly-spaced"},
  "split": {"train_per_category": 1, "test_per_category": 1, "seed": 1}
})");
}

TEST(MakefileDatasets, FetchesVerifiesAndUnpacksFromALocalMirror) {
  ScratchDir dir;
  makeTar(dir / "mirror", "apple_1", 3);
  makeTar(dir / "mirror", "lime_1", 2);
  writeManifest(dir, sha256(dir / "mirror" / "apple_1.tar"),
                std::to_string(fs::file_size(dir / "mirror" / "lime_1.tar")));
  ASSERT_EQ(sh(makeCommand(dir)), 0) << test::readText(dir / "make.err");
  const fs::path root = dir / "data" / "wrgbd" / "rgbd-dataset";
  EXPECT_TRUE(fs::exists(root / "apple" / "apple_1" / "apple_1_1_3.pcd"));
  EXPECT_TRUE(fs::exists(root / "lime" / "lime_1" / "lime_1_1_2.pcd"));

  // Resumable: a second run fetches nothing (the mirror may even be gone).
  fs::remove_all(dir / "mirror");
  EXPECT_EQ(sh(makeCommand(dir)), 0) << test::readText(dir / "make.err");

  // The selection step reads the unpacked folder.
  const auto r = test::runTool("ccvfh-dataset", "select " + shellQuote((dir / "manifests" / "wrgbd-table1.json").string()) +
                                                    " " + shellQuote((dir / "data" / "wrgbd").string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("apple_1_1_1.pcd"), std::string::npos);
  EXPECT_NE(r.out.find("lime_1_1_2.pcd"), std::string::npos);
}

TEST(MakefileDatasets, FetchesTheCroppedReleaseLikeThePointClouds) {
  ScratchDir dir;
  makeTar(dir / "mirror", "apple_1", 3, true);
  makeTar(dir / "mirror", "lime_1", 2, true);
  writeManifest(dir, sha256(dir / "mirror" / "apple_1.tar"), std::to_string(fs::file_size(dir / "mirror" / "lime_1.tar")),
                "wrgbd-table1-crops.json");
  ASSERT_EQ(sh(makeCommand(dir, true)), 0) << test::readText(dir / "make.err");
  const fs::path inst = dir / "data" / "wrgbd-crops" / "rgbd-dataset" / "apple" / "apple_1";
  for (const char* suffix : {"_crop.png", "_depthcrop.png", "_maskcrop.png", "_loc.txt"})
    EXPECT_TRUE(fs::exists(inst / (std::string("apple_1_1_3") + suffix))) << suffix;
  EXPECT_FALSE(fs::exists(inst / "apple_1_1_1.pcd"));
  EXPECT_TRUE(fs::exists(inst / ".complete"));
  EXPECT_NE(test::readText(dir / "make.err").find("apple_1: 3 frames (12 files)"), std::string::npos) << test::readText(dir / "make.err");
  fs::remove_all(dir / "mirror");
  EXPECT_EQ(sh(makeCommand(dir, true)), 0) << test::readText(dir / "make.err");

  // A wrong checksum: nothing marked complete.
  ScratchDir bad;
  makeTar(bad / "mirror", "apple_1", 1, true);
  makeTar(bad / "mirror", "lime_1", 1, true);
  writeManifest(bad, std::string(64, 'a'), "1", "wrgbd-table1-crops.json");
  EXPECT_NE(sh(makeCommand(bad, true)), 0);
  EXPECT_NE(test::readText(bad / "make.err").find("sha256"), std::string::npos);
  EXPECT_FALSE(fs::exists(bad / "data" / "wrgbd-crops" / "rgbd-dataset" / "apple" / "apple_1" / ".complete"));
}

TEST(MakefileDatasets, RefusesAnArchiveWithTheWrongChecksum) {
  ScratchDir dir;
  makeTar(dir / "mirror", "apple_1", 1);
  makeTar(dir / "mirror", "lime_1", 1);
  writeManifest(dir, std::string(64, 'a'), "1");
  EXPECT_NE(sh(makeCommand(dir)), 0);
  const std::string err = test::readText(dir / "make.err");
  EXPECT_NE(err.find("sha256"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "data" / "wrgbd" / "rgbd-dataset" / "apple" / "apple_1" / ".complete"));
}

TEST(CcvfhDataset, ShippedManifestsAreValid) {
  const std::string dir = std::string(CCVFH_SOURCE_DIR) + "/data-manifests/";
  const auto r = test::runTool("ccvfh-dataset", "check " + dir + "wrgbd-table1.json " + dir + "synth-table1.json " + dir +
                                                    "paper-table2.json " + dir + "synth-table2.json " + dir +
                                                    "wrgbd-scenes-v1.json " + dir + "wrgbd-table1-crops.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// The Scenes v1 release as one tar: rgbd-scenes/<place>/<place>_<n>/ frames and <place>_<n>.mat.
TEST(MakefileDatasets, FetchesAndUnpacksTheScenesArchiveFromALocalMirror) {
  ScratchDir dir;
  const fs::path src = dir / "mirror" / "src" / "rgbd-scenes" / "table";
  fs::create_directories(src / "table_1");
  test::writeText(src / "table_1" / "table_1_1.png", "png");
  test::writeText(src / "table_1" / "table_1_1_depth.png", "png");
  test::writeText(src / "table_1.mat", "mat");
  ASSERT_EQ(sh("tar -cf " + shellQuote((dir / "mirror" / "rgbd-scenes.tar").string()) + " -C " +
               shellQuote((dir / "mirror" / "src").string()) + " rgbd-scenes"), 0);
  fs::create_directories(dir / "manifests");
  test::writeText(dir / "manifests" / "wrgbd-scenes-v1.json", R"({
  "manifest_version": 1, "name": "wrgbd-scenes-test", "kind": "washington-scenes", "source": "real",
  "description": "mirror test", "archive_base_url": "https://example.invalid/none",
  "archive": {"name": "rgbd-scenes.tar", "bytes": )" + std::to_string(fs::file_size(dir / "mirror" / "rgbd-scenes.tar")) +
                                                               R"(, "sha256": ")" + sha256(dir / "mirror" / "rgbd-scenes.tar") + R"("},
  "scene_videos": [{"name": "table_1", "place": "table", "frames": 1}],
  "categories": [{"name": "bowl"}]})");
  const std::string make = std::string("make -s -C ") + shellQuote(CCVFH_SOURCE_DIR) +
                           " -f Makefile.datasets wrgbd-scenes DATA=" + shellQuote((dir / "data").string()) +
                           " MANIFESTS=" + shellQuote((dir / "manifests").string()) + " WRGBD_SCENES_MIRROR=" +
                           shellQuote((dir / "mirror").string()) + " BIN=" + shellQuote(CCVFH_TOOL_DIR) + " 2>" +
                           shellQuote((dir / "make.err").string());
  ASSERT_EQ(sh(make), 0) << test::readText(dir / "make.err");
  const fs::path root = dir / "data" / "wrgbd-scenes" / "rgbd-scenes" / "table";
  EXPECT_TRUE(fs::exists(root / "table_1" / "table_1_1_depth.png"));
  EXPECT_TRUE(fs::exists(root / "table_1.mat"));
  fs::remove_all(dir / "mirror");
  EXPECT_EQ(sh(make), 0) << test::readText(dir / "make.err");  // done: nothing fetched again
}

TEST(CcvfhDataset, DamagedOrForeignLabelFileIsExit2WithOneLine) {
  ScratchDir dir;
  fs::create_directories(dir / "seg");
  test::writeText(dir / "seg" / "segments.json", R"({"input": {"path": "table_1_1.png"}, "objects": []})");
  test::writeText(dir / "garbage.mat", std::string(200, 'z'));
  test::writeText(dir / "text.mat", "MATLAB 5.0 MAT-file, but only this line\n");
  for (const char* mat : {"garbage.mat", "text.mat", "missing.mat"}) {
    const auto r = test::runTool("ccvfh-dataset", "label-boxes " + shellQuote((dir / "seg").string()) + " --boxes " +
                                                      shellQuote((dir / mat).string()) + " --output " +
                                                      shellQuote((dir / "t.csv").string()));
    EXPECT_EQ(r.exit_code, 2) << mat << ": " << r.err;
    EXPECT_NE(r.err.find(mat), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "t.csv"));
  }
}

TEST(CcvfhDataset, BrokenManifestIsExit2WithOneLine) {
  ScratchDir dir;
  test::writeText(dir / "m.json", R"({"manifest_version": 1, "name": "x", "kind": "washington-objects",
    "source": "real", "description": "d", "videos": [1], "categories": []})");
  const auto r = test::runTool("ccvfh-dataset", "check " + shellQuote((dir / "m.json").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("m.json"), std::string::npos);
  EXPECT_NE(r.err.find("categories"), std::string::npos) << r.err;
}

TEST(CcvfhDataset, SelectsEvenlySpacedCloudsPerCategory) {
  ScratchDir dir;
  const fs::path root = dir / "rgbd-dataset";
  for (int inst = 1; inst <= 2; ++inst)
    for (int v : {1, 2, 4})
      for (int f = 1; f <= 5; ++f) {
        const std::string name = "food_box_" + std::to_string(inst);
        fs::create_directories(root / "food_box" / name);
        test::writeText(root / "food_box" / name / (name + "_" + std::to_string(v) + "_" + std::to_string(f) + ".pcd"), kCloud);
      }
  test::writeText(dir / "m.json", R"({"manifest_version": 1, "name": "x", "kind": "washington-objects",
    "source": "real", "description": "d", "videos": [1, 2, 4], "categories": [{"name": "food_box"}],
    "selection": {"per_category": 6, "rule": "evenly-spaced"},
    "split": {"train_per_category": 4, "test_per_category": 2, "seed": 3}})");
  const auto r = test::runTool("ccvfh-dataset", "select " + shellQuote((dir / "m.json").string()) + " " + shellQuote(dir.path().string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 30 clouds, 6 kept: indices 0, 5, 10, 15, 20, 25 of (instance, video, frame) order.
  for (const char* want : {"food_box_1_1_1.pcd", "food_box_1_2_1.pcd", "food_box_1_4_1.pcd", "food_box_2_1_1.pcd",
                           "food_box_2_2_1.pcd", "food_box_2_4_1.pcd"})
    EXPECT_NE(r.out.find(want), std::string::npos) << want << "\n" << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 6);
}

}  // namespace
}  // namespace ccvfh
