#include "evaluate/box_truth.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "support/test_support.hpp"

namespace ccvfh::evaluate {
namespace {
using test::ScratchDir;

TEST(BoxTruth, IouOfInclusivePixelRectangles) {
  EXPECT_DOUBLE_EQ(rectIou({0, 0, 9, 9}, {0, 0, 9, 9}), 1.0);
  EXPECT_DOUBLE_EQ(rectIou({0, 0, 9, 9}, {10, 0, 19, 9}), 0.0);
  // 10x10 and 10x10 overlapping in 5x10: 50 / 150.
  EXPECT_DOUBLE_EQ(rectIou({0, 0, 9, 9}, {5, 0, 14, 9}), 50.0 / 150.0);
}

TEST(BoxTruth, GreedyMatchingIsOneToOneByIou) {
  // Segment 0 overlaps both boxes; box 1 is its better match, so box 0 goes to segment 1.
  const std::vector<PixelRect> segs = {{0, 0, 9, 9}, {0, 0, 11, 9}};
  const std::vector<PixelRect> boxes = {{0, 0, 11, 9}, {0, 0, 9, 9}};
  const auto m = matchRectsGreedy(segs, boxes, 0.5);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].segment, 0u);
  EXPECT_EQ(m[0].box, 1u);
  EXPECT_EQ(m[1].segment, 1u);
  EXPECT_EQ(m[1].box, 0u);
  // Below the threshold nothing matches.
  EXPECT_TRUE(matchRectsGreedy({{0, 0, 9, 9}}, {{5, 0, 14, 9}}, 0.5).empty());
}

TEST(BoxTruth, FrameNumberFromWashingtonNames) {
  EXPECT_EQ(washingtonFrameNumber("a/table_1_60.png"), 60);
  EXPECT_EQ(washingtonFrameNumber("kitchen_small_1_7.png"), 7);
  EXPECT_THROW(washingtonFrameNumber("scene.png"), io::InputError);
  EXPECT_THROW(washingtonFrameNumber("table_1_0.png"), io::InputError);
}

TEST(BoxTruth, SegmentsMatchBoxesAndUnmatchedOnesAreCountedApart) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "seg");
  io::writeJsonFile(dir / "seg" / "segments.json",
                    {{"input", {{"path", "frames/table_1_2.png"}}},
                     {"objects", {{{"id", 1}, {"pixel_box", {10, 20, 30, 40}}},     // the mug
                                  {{"id", 2}, {"pixel_box", {300, 300, 50, 50}}}}}});  // a stapler
  io::SceneBoxLabels labels;
  labels.frames.resize(2);
  labels.frames[1] = {{"coffee_mug", 1, 10, 20, 39, 59}, {"cap", 2, 500, 400, 520, 420}};
  const FrameBoxMatch m = matchSegmentsToBoxes(dir / "seg", labels);
  EXPECT_EQ(m.frame, 2);
  ASSERT_EQ(m.segments.size(), 2u);
  EXPECT_EQ(m.segments[0].id, "frames/table_1_2.png#1");
  EXPECT_EQ(m.segments[0].label, "coffee_mug");
  EXPECT_EQ(m.segments[0].instance, "coffee_mug_1");
  EXPECT_DOUBLE_EQ(m.segments[0].iou, 1.0);
  EXPECT_TRUE(m.segments[1].label.empty());
  const nlohmann::json d = detectionSummary({m}, 0.5);
  EXPECT_EQ(d["overall"]["labelled"], 2);
  EXPECT_EQ(d["overall"]["found"], 1);
  EXPECT_DOUBLE_EQ(d["overall"]["recall"].get<double>(), 0.5);
  EXPECT_EQ(d["overall"]["unmatched_segments"], 1);
  EXPECT_EQ(d["categories"]["cap"]["found"], 0);
  EXPECT_EQ(d["categories"]["coffee_mug"]["recall"], 1.0);
  // A frame beyond the label file.
  labels.frames.resize(1);
  EXPECT_THROW(matchSegmentsToBoxes(dir / "seg", labels), io::InputError);
}

}  // namespace
}  // namespace ccvfh::evaluate
