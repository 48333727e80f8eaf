#include "evaluate/end_to_end.hpp"

#include <gtest/gtest.h>

#include "io/feature_table.hpp"
#include "io/input_error.hpp"

namespace ccvfh::evaluate {
namespace {

SegmentTruth seg(const std::string& id, const std::string& label) {
  SegmentTruth t;
  t.id = id;
  t.label = label;
  return t;
}

// Two labelled caps, one mug and one bowl; five segments: a cap right, a cap called mug, the mug
// called unknown, the blinds called cap, the sill called unknown. The bowl has no segment.
EndToEndTruth handMadeScene() {
  EndToEndTruth t;
  t.segments = {seg("f#1", "cap"), seg("f#2", "cap"), seg("f#3", "coffee_mug"), seg("f#4", ""), seg("f#5", "")};
  t.labelled = {{"cap", 2}, {"coffee_mug", 1}, {"bowl", 1}};
  return t;
}

TEST(EndToEnd, CountsEverySegmentAsTheIssueDefinesIt) {
  const std::map<std::string, std::string> predicted = {
      {"f#1", "cap"}, {"f#2", "coffee_mug"}, {"f#3", io::kUnknownLabel}, {"f#4", "cap"}, {"f#5", io::kUnknownLabel}};
  const EndToEndMetrics m = scoreEndToEnd(handMadeScene(), predicted, "p.csv");
  ASSERT_EQ(m.per_class.size(), 3u);  // bowl, cap, coffee_mug (by name)
  const EndToEndScores &bowl = m.per_class[0], &cap = m.per_class[1], &mug = m.per_class[2];
  EXPECT_EQ(bowl.name, "bowl");
  EXPECT_EQ(bowl.tp, 0u);
  EXPECT_EQ(bowl.fn, 1u);  // missed by the segmentation
  EXPECT_EQ(cap.tp, 1u);
  EXPECT_EQ(cap.fp, 1u);   // the blinds
  EXPECT_EQ(cap.fn, 1u);   // the cap called mug
  EXPECT_DOUBLE_EQ(cap.precision, 0.5);
  EXPECT_DOUBLE_EQ(cap.recall, 0.5);
  EXPECT_EQ(mug.tp, 0u);
  EXPECT_EQ(mug.fp, 1u);   // the cap called mug
  EXPECT_EQ(mug.fn, 1u);   // the mug called unknown: no FP for anybody
  // Micro: 1 TP, 2 FP, 4 labelled.
  EXPECT_EQ(m.overall.tp, 1u);
  EXPECT_EQ(m.overall.fp, 2u);
  EXPECT_EQ(m.overall.fn, 3u);
  EXPECT_DOUBLE_EQ(m.overall.precision, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.overall.recall, 0.25);
  EXPECT_NEAR(m.overall.f1, 2 * (1.0 / 3) * 0.25 / (1.0 / 3 + 0.25), 1e-12);
  EXPECT_EQ(m.unknown, 2u);
  EXPECT_EQ(m.unknown_matched, 1u);
  EXPECT_EQ(m.background_fp, 1u);
  EXPECT_EQ(m.confused_fp, 1u);
  EXPECT_EQ(m.unpredicted, 0u);
}

TEST(EndToEnd, ClassNamesCompareAsThePaperWritesThemAndUnpredictedSegmentsAreNoClaim) {
  const EndToEndMetrics m = scoreEndToEnd(handMadeScene(), {{"f#1", "Cap"}, {"f#3", "Coffee mug"}}, "p.csv");
  EXPECT_EQ(m.overall.tp, 2u);
  EXPECT_EQ(m.overall.fp, 0u);
  EXPECT_EQ(m.unpredicted, 3u);
  EXPECT_DOUBLE_EQ(m.overall.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.overall.recall, 0.5);
}

TEST(EndToEnd, NothingClaimedGivesZeroPrecisionNamedUndefined) {
  std::map<std::string, std::string> all_unknown;
  for (const auto& s : handMadeScene().segments) all_unknown[s.id] = io::kUnknownLabel;
  const EndToEndMetrics m = scoreEndToEnd(handMadeScene(), all_unknown, "p.csv");
  EXPECT_EQ(m.overall.tp + m.overall.fp, 0u);
  EXPECT_EQ(m.overall.precision, 0.0);
  EXPECT_NE(std::find(m.overall.undefined.begin(), m.overall.undefined.end(), "precision"), m.overall.undefined.end());
  const auto j = toJson(m);
  EXPECT_EQ(j["format"], "ccvfh-end-to-end/1");
  const std::string table = endToEndTable(m);
  EXPECT_NE(table.find("| **overall** | 0.00% | 0.00% | 0.00 | 0 | 0 | 4 |"), std::string::npos) << table;
  EXPECT_NE(table.find("5 segments: 5 called unknown (3 of them labelled objects)"), std::string::npos) << table;
  EXPECT_EQ(j["segments"]["unknown"], 5);
}

TEST(EndToEnd, ADistractorIsBackgroundAndItsRejectionsAreCounted) {
  EndToEndTruth t;
  t.segments = {seg("s#1", "cup"), seg("s#2", io::kUnknownLabel), seg("s#3", io::kUnknownLabel)};
  t.labelled = {{"cup", 1}};
  const EndToEndMetrics m =
      scoreEndToEnd(t, {{"s#1", "cup"}, {"s#2", "cup"}, {"s#3", io::kUnknownLabel}}, "p.csv");
  EXPECT_EQ(m.overall.tp, 1u);
  EXPECT_EQ(m.overall.fp, 1u);
  EXPECT_EQ(m.background_fp, 1u);
  EXPECT_EQ(m.unknown_matched, 0u);
  EXPECT_EQ(m.distractor_segments, 2u);
  EXPECT_EQ(m.distractor_rejected, 1u);
  EXPECT_EQ(toJson(m)["distractors"]["rejected"], 1);
}

TEST(EndToEnd, APredictionOfAnotherRunIsAnInputError) {
  EXPECT_THROW(scoreEndToEnd(handMadeScene(), {{"other#1", "cap"}}, "p.csv"), io::InputError);
}

TEST(EndToEnd, BoxFramesCountEveryBoxAsAnObject) {
  FrameBoxMatch f;
  f.segments = {seg("a#1", "cap"), seg("a#2", "")};
  f.boxes.resize(3);
  f.boxes[0].category = "cap";
  f.boxes[1].category = "cap";
  f.boxes[2].category = "bowl";
  const EndToEndTruth t = endToEndTruth(std::vector<FrameBoxMatch>{f, f});
  EXPECT_EQ(t.segments.size(), 4u);
  EXPECT_EQ(t.labelled.at("cap"), 4u);
  EXPECT_EQ(t.labelled.at("bowl"), 2u);
}

TEST(EndToEnd, PredictionsCsvKeepsTheTruthsOrderAndEmptyScores) {
  const std::string csv =
      endToEndPredictionsCsv(handMadeScene(), {{"f#2", {"cap", 0.25}}, {"f#1", {io::kUnknownLabel, std::nullopt}}});
  EXPECT_EQ(csv, "id,predicted,score\nf#1,unknown,\nf#2,cap,0.25\n");
}

}  // namespace
}  // namespace ccvfh::evaluate
