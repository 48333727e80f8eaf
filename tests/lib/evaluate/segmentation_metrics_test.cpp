#include "evaluate/segmentation_metrics.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/test_support.hpp"

namespace ccvfh::evaluate {
namespace {

io::LabelImage image(std::vector<std::uint32_t> l) {
  io::LabelImage li;
  li.width = static_cast<std::uint32_t>(l.size());
  li.height = 1;
  li.labels = std::move(l);
  return li;
}

TEST(SegmentationMetrics, MergesPartsByLabelOverTenAndIgnoresInvalidPoints) {
  // Object 2 has two parts (21, 22); object 3 one part; 1 = table; 0 = invalid.
  const auto truth = image({0, 1, 1, 21, 21, 22, 22, 31, 31, 31, 0, 0});
  // Segment 1 covers both parts of object 2 (plus an invalid point, which does not count);
  // segment 2 covers a third of object 3 and a table point; segment 5 only the table.
  const auto seg = image({1, 5, 2, 1, 1, 1, 1, 2, 0, 0, 2, 0});
  const SegmentationScore s = scoreSegmentation(truth, seg);
  EXPECT_EQ(s.objects, 2u);
  EXPECT_EQ(s.segments, 3u);
  EXPECT_EQ(s.objects_found, 1u);
  EXPECT_EQ(s.correct_segments, 1u);
  ASSERT_EQ(s.matches.size(), 3u);
  EXPECT_EQ(s.matches[0].segment, 1u);
  EXPECT_EQ(*s.matches[0].truth_object, 2u);
  EXPECT_DOUBLE_EQ(s.matches[0].iou, 1.0);
  EXPECT_EQ(*s.matches[1].truth_object, 3u);
  EXPECT_DOUBLE_EQ(s.matches[1].iou, 1.0 / 4.0);  // 1 shared of {3 object + 2 segment - 1}
  EXPECT_FALSE(s.matches[2].truth_object);
  EXPECT_DOUBLE_EQ(s.sum_best_iou, 1.25);

  const auto j = segmentationMetricsJson({{"t.pcd", "l.pcd", s}});
  EXPECT_DOUBLE_EQ(j["overall"]["recall"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["overall"]["precision"].get<double>(), 1.0 / 3.0);
  EXPECT_NEAR(j["overall"]["f1"].get<double>(), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(j["overall"]["mean_best_iou"].get<double>(), 0.625);
  EXPECT_TRUE(j["scenes"][0]["matches"][2]["truth_object"].is_null());
}

TEST(SegmentationMetrics, EmptyCasesGiveNullNotNaN) {
  const auto s = scoreSegmentation(image({1, 1, 0}), image({0, 0, 0}));
  const auto j = segmentationMetricsJson({{"t", "l", s}});
  EXPECT_TRUE(j["overall"]["recall"].is_null());
  EXPECT_TRUE(j["overall"]["f1"].is_null());
  EXPECT_EQ(j.dump().find("nan"), std::string::npos);
}

TEST(SegmentationMetrics, SizeMismatchNamesBothFiles) {
  try {
    scoreSegmentation(image({1, 2}), image({1}), "gt.pcd", "labels.pcd");
    FAIL();
  } catch (const io::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gt.pcd"), std::string::npos);
    EXPECT_NE(m.find("labels.pcd"), std::string::npos);
  }
}

TEST(SegmentationMetrics, SceneNumberIsTheDigitsEndingTheFileName) {
  EXPECT_EQ(sceneNumber("data/mosd-learn/learn17.pcd"), 17);
  EXPECT_EQ(sceneNumber("test055.pcd"), 55);
  EXPECT_FALSE(sceneNumber("dir7/truth.pcd"));
}

TEST(SegmentationMetrics, GroupsPoolTheirScenesOnly) {
  // Scene 3: one object found; scene 4: one object missed (its segment covers the table).
  const auto found = scoreSegmentation(image({1, 21, 21}), image({0, 1, 1}));
  const auto missed = scoreSegmentation(image({1, 21, 21}), image({1, 0, 0}));
  const std::vector<SceneGroup> groups = {{"a", {{3, 3}}}, {"b", {{0, 2}, {4, 9}}}, {"none", {{20, 30}}}};
  const auto j = segmentationMetricsJson({{"s3.pcd", "l", found}, {"s4.pcd", "l", missed}}, groups);
  ASSERT_EQ(j["groups"].size(), 3u);
  EXPECT_EQ(j["groups"][0]["name"], "a");
  EXPECT_EQ(j["groups"][0]["scenes"], 1);
  EXPECT_DOUBLE_EQ(j["groups"][0]["f1"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["groups"][1]["recall"].get<double>(), 0.0);
  EXPECT_EQ(j["groups"][2]["scenes"], 0);
  EXPECT_TRUE(j["groups"][2]["f1"].is_null());
  EXPECT_DOUBLE_EQ(j["overall"]["recall"].get<double>(), 0.5);
}

TEST(SegmentationMetrics, GroupsFileAndPresets) {
  test::ScratchDir dir;
  test::writeText(dir / "g.txt", "# mine\nsmall 0 4\nbig 5 9  # rest\n\nsmall 20 21\n");
  const auto g = sceneGroups((dir / "g.txt").string());
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].name, "small");
  ASSERT_EQ(g[0].ranges.size(), 2u);
  EXPECT_EQ(g[0].ranges[1], std::make_pair(20, 21));
  EXPECT_EQ(sceneGroups("mosd-test").back().name, "complex");
  EXPECT_EQ(sceneGroups("mosd-learn").back().ranges.front(), std::make_pair(33, 44));
  test::writeText(dir / "bad.txt", "small 0\n");
  EXPECT_THROW(sceneGroups((dir / "bad.txt").string()), io::InputError);
  EXPECT_THROW(sceneGroups((dir / "absent.txt").string()), io::InputError);
}

}  // namespace
}  // namespace ccvfh::evaluate
