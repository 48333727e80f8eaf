// The Washington cropped image release through the tools: ccvfh-synth writes it, ccvfh-dataset
// selects and links it, ccvfh-describe reads it like the point-cloud release, and a bad frame is
// one line and exit 2 (ccvfh-segment over many: skipped with a warning).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "io/feature_table.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::shellQuote;

std::string q(const fs::path& p) { return shellQuote(p.string()); }

// Two categories, one instance each, two frames per video: 6 captures per category.
void synthesise(const fs::path& out, const std::string& form) {
  const auto r = runTool("ccvfh-synth", "objects --output " + q(out) + " --seed 3 --categories apple,cereal_box --instances 1 "
                                        "--frames-per-video 2 --form " + form);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

std::size_t countFiles(const fs::path& dir, const std::string& suffix) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    n += name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

TEST(WashingtonImagesCli, TheCropFormOfASyntheticSetGivesThePointCloudFormsDescriptors) {
  test::ScratchDir dir;
  synthesise(dir / "pcd", "pcd");
  synthesise(dir / "crop", "crop");
  EXPECT_EQ(countFiles(dir / "crop", ".pcd"), 0u);
  for (const char* suffix : {"_crop.png", "_depthcrop.png", "_maskcrop.png", "_loc.txt"})
    EXPECT_EQ(countFiles(dir / "crop", suffix), 12u) << suffix;
  auto r = runTool("ccvfh-describe", q(dir / "pcd" / "rgbd-dataset") + " --output " + q(dir / "pcd.csv") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The crops with the renderer's camera, which ccvfh-synth writes beside them.
  r = runTool("ccvfh-describe", q(dir / "crop" / "rgbd-dataset") + " --camera " + q(dir / "crop" / "camera.json") +
                                    " --output " + q(dir / "crop.csv") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::FeatureTable a = io::readFeatureTable(dir / "pcd.csv"), b = io::readFeatureTable(dir / "crop.csv");
  ASSERT_EQ(a.rows(), 12u);
  ASSERT_EQ(b.rows(), 12u);
  EXPECT_EQ(a.labels, b.labels);
  for (std::size_t i = 0; i < a.rows(); ++i) {
    // Row i is the same frame: apple_1_1_1.pcd beside apple_1_1_1_crop.png.
    const std::string frame = fs::path(a.ids[i]).stem().string();
    EXPECT_EQ(fs::path(b.ids[i]).filename().string(), frame + "_crop.png");
  }
  // The same points give the same descriptors, byte for byte.
  EXPECT_EQ(a.values, b.values);
}

// The shared real frames as the two releases' layouts (<category>/<instance>/ under cropped/ and
// full/): every crop's row equals its full frame's row, label and values.
TEST(WashingtonImagesCli, TheRealCroppedAndFullLayoutsGiveTheSameRows) {
  CCVFH_REQUIRE_REAL_DATA(root, "wrgbd-object-images");
  test::ScratchDir dir;
  for (const char* form : {"cropped", "full"}) {
    const auto r = runTool("ccvfh-describe", q(root / form) + " --output " + q(dir / (std::string(form) + ".csv")) + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const io::FeatureTable crops = io::readFeatureTable(dir / "cropped.csv"), full = io::readFeatureTable(dir / "full.csv");
  ASSERT_EQ(crops.rows(), 10u);
  ASSERT_EQ(full.rows(), 11u);  // the full release holds a third ball frame
  std::size_t matched = 0;
  for (std::size_t i = 0; i < crops.rows(); ++i) {
    const std::string name = fs::path(crops.ids[i]).filename().string();
    const std::string frame = name.substr(0, name.size() - std::string("_crop.png").size());
    for (std::size_t j = 0; j < full.rows(); ++j) {
      if (fs::path(full.ids[j]).filename().string() != frame + ".png") continue;
      EXPECT_EQ(crops.labels[i], full.labels[j]) << frame;
      EXPECT_TRUE(std::equal(crops.row(i), crops.row(i) + crops.dimension, full.row(j))) << frame;
      ++matched;
    }
  }
  EXPECT_EQ(matched, 10u);
  EXPECT_EQ(crops.labels.front(), "apple");
}

TEST(WashingtonImagesCli, ASelectionOfCropsLinksEveryFileOfEachFrameAndDescribes) {
  test::ScratchDir dir;
  synthesise(dir / "crop", "crop");
  test::writeText(dir / "m.json", R"({"manifest_version": 1, "name": "x", "kind": "washington-objects",
    "source": "real", "description": "d", "videos": [1, 2, 4], "categories": [{"name": "apple"}, {"name": "cereal_box"}],
    "selection": {"per_category": 4, "rule": "evenly-spaced"},
    "split": {"train_per_category": 3, "test_per_category": 1, "seed": 3}})");
  auto r = runTool("ccvfh-dataset", "select " + q(dir / "m.json") + " " + q(dir / "crop") + " --link-into " + q(dir / "sel"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 8) << r.out;
  EXPECT_NE(r.out.find("apple_1_1_1_crop.png"), std::string::npos) << r.out;
  EXPECT_EQ(countFiles(dir / "sel", "_crop.png"), 8u);
  EXPECT_EQ(countFiles(dir / "sel", "_loc.txt"), 8u);
  EXPECT_EQ(countFiles(dir / "sel", "_maskcrop.png"), 8u);
  r = runTool("ccvfh-describe", q(dir / "sel" / "rgbd-dataset") + " --output " + q(dir / "f.csv") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(io::readFeatureTable(dir / "f.csv").rows(), 8u);
}

TEST(WashingtonImagesCli, ABadCropIsOneLineAndExit2AndABatchOfScenesSkipsIt) {
  test::ScratchDir dir;
  synthesise(dir / "crop", "crop");
  const fs::path inst = dir / "crop" / "rgbd-dataset" / "apple" / "apple_1";
  fs::remove(inst / "apple_1_2_1_loc.txt");
  auto r = runTool("ccvfh-describe", q(dir / "crop" / "rgbd-dataset") + " --output " + q(dir / "f.csv") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((inst / "apple_1_2_1_crop.png").string() + ": has no location file apple_1_2_1_loc.txt beside it"),
            std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "f.csv"));

  r = runTool("ccvfh-segment", q(inst / "apple_1_1_1_crop.png") + " " + q(inst / "apple_1_2_1_crop.png") + " --output " + q(dir / "seg"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("apple_1_2_1_crop.png: has no location file"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "seg" / "apple_1_1_1_crop" / "segments.json")) << r.err;

  // One frame in two forms in one folder would be described twice.
  test::writeText(inst / "apple_1_1_1.pcd", "");
  r = runTool("ccvfh-describe", q(dir / "crop" / "rgbd-dataset") + " --output " + q(dir / "f.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds one frame in two forms: apple_1_1_1.pcd and apple_1_1_1_crop.png"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ccvfh
