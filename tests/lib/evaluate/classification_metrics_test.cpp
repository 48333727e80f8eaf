#include "evaluate/classification_metrics.hpp"

#include <gtest/gtest.h>

#include "evaluate/classification_report.hpp"
#include "io/png_codec.hpp"
#include "support/test_support.hpp"

namespace ccvfh::evaluate {
namespace {

std::vector<std::string> repeat(std::initializer_list<std::pair<const char*, int>> parts) {
  std::vector<std::string> v;
  for (const auto& [s, n] : parts) v.insert(v.end(), n, s);
  return v;
}

// Ten rows, three classes. Confusion (rows true, columns predicted):
//        a  b  c
//   a    3  1  0
//   b    0  2  1
//   c    2  0  1
// a: TP 3, FN 1, FP 2, TN 10-3-1-2 = 4 -> recall 3/4, precision 3/5, accuracy 7/10,
//    F1 = 2 (3/5)(3/4) / (3/5 + 3/4) = 0.9 / 1.35 = 2/3
// b: TP 2, FN 1, FP 1, TN 6 -> recall 2/3, precision 2/3, accuracy 8/10, F1 2/3
// c: TP 1, FN 2, FP 1, TN 6 -> recall 1/3, precision 1/2, accuracy 7/10,
//    F1 = 2 (1/2)(1/3) / (5/6) = 2/5
// overall accuracy 6/10; macro recall (3/4 + 2/3 + 1/3)/3 = 7/12, precision (3/5 + 2/3 + 1/2)/3 = 53/90,
// accuracy (7 + 8 + 7)/30 = 11/15, F1 (2/3 + 2/3 + 2/5)/3 = 26/45.
TEST(ClassificationMetrics, HandCountedThreeClassExample) {
  const auto truth = repeat({{"a", 4}, {"b", 3}, {"c", 3}});
  const auto pred = repeat({{"a", 3}, {"b", 1}, {"b", 2}, {"c", 1}, {"c", 1}, {"a", 2}});
  const auto m = scoreClassification({"a", "b", "c"}, truth, pred);
  ASSERT_EQ(m.classes, (std::vector<std::string>{"a", "b", "c"}));
  const std::vector<std::vector<std::size_t>> confusion = {{3, 1, 0}, {0, 2, 1}, {2, 0, 1}};
  EXPECT_EQ(m.confusion, confusion);
  const auto& a = m.per_class[0];
  EXPECT_EQ(a.tp, 3u); EXPECT_EQ(a.fn, 1u); EXPECT_EQ(a.fp, 2u); EXPECT_EQ(a.tn, 4u);
  EXPECT_DOUBLE_EQ(a.recall, 0.75);
  EXPECT_DOUBLE_EQ(a.precision, 0.6);
  EXPECT_DOUBLE_EQ(a.accuracy, 0.7);
  EXPECT_DOUBLE_EQ(a.f1, 2.0 / 3.0);
  const auto& b = m.per_class[1];
  EXPECT_EQ(b.tp, 2u); EXPECT_EQ(b.fn, 1u); EXPECT_EQ(b.fp, 1u); EXPECT_EQ(b.tn, 6u);
  EXPECT_DOUBLE_EQ(b.recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(b.precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(b.accuracy, 0.8);
  EXPECT_DOUBLE_EQ(b.f1, 2.0 / 3.0);
  const auto& c = m.per_class[2];
  EXPECT_EQ(c.tp, 1u); EXPECT_EQ(c.fn, 2u); EXPECT_EQ(c.fp, 1u); EXPECT_EQ(c.tn, 6u);
  EXPECT_DOUBLE_EQ(c.recall, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.precision, 0.5);
  EXPECT_DOUBLE_EQ(c.accuracy, 0.7);
  EXPECT_DOUBLE_EQ(c.f1, 0.4);
  EXPECT_DOUBLE_EQ(m.overall_accuracy, 0.6);
  EXPECT_EQ(m.macro.classes, 3u);
  EXPECT_DOUBLE_EQ(m.macro.recall, 7.0 / 12.0);
  EXPECT_DOUBLE_EQ(m.macro.precision, 53.0 / 90.0);
  EXPECT_DOUBLE_EQ(m.macro.accuracy, 11.0 / 15.0);
  EXPECT_DOUBLE_EQ(m.macro.f1, 26.0 / 45.0);
  for (const auto& s : m.per_class) EXPECT_TRUE(s.undefined.empty());
}

TEST(ClassificationMetrics, UndefinedRatiosAndUnknownLabels) {
  // Model classes a, b, d; d never occurs nor is predicted. Truth "e" is no model class.
  const std::vector<std::string> truth = {"a", "a", "b", "e"}, pred = {"a", "b", "b", "a"};
  const auto m = scoreClassification({"a", "b", "d"}, truth, pred);
  ASSERT_EQ(m.classes, (std::vector<std::string>{"a", "b", "d", "e"}));
  const auto& d = m.per_class[2];
  EXPECT_EQ(d.tn, 4u);
  EXPECT_EQ(d.recall, 0.0);
  EXPECT_EQ(d.accuracy, 1.0);
  EXPECT_EQ(d.undefined, (std::vector<std::string>{"recall", "precision", "f1"}));
  const auto& e = m.per_class[3];
  EXPECT_FALSE(e.in_model);
  EXPECT_EQ(e.fn, 1u);
  EXPECT_EQ(m.per_class[0].fp, 1u);  // the "e" row predicted as a
  EXPECT_DOUBLE_EQ(m.overall_accuracy, 0.5);
  EXPECT_EQ(m.macro.classes, 3u);  // d is not averaged: nothing to score
  EXPECT_THROW(scoreClassification({"a"}, {"a"}, {"z"}), std::logic_error);
}

TEST(ClassificationMetrics, PaperNumberFormats) {
  EXPECT_EQ(formatPercent(1.0), "100%");
  EXPECT_EQ(formatPercent(0.7143), "71.43%");
  EXPECT_EQ(formatPercent(0.99999), "99.999%");
  EXPECT_EQ(formatF1(0.9976), "0.998");
  EXPECT_EQ(formatF1(1.0), "1");
  EXPECT_EQ(formatF1(0.7777), "0.78");
  EXPECT_EQ(displayClassName("cereal_box"), "Cereal box");
  EXPECT_EQ(classKey("Cereal box"), "cereal_box");
  EXPECT_EQ(classKey("Food-Box"), "food_box");
}

TEST(ClassificationReport, WritesAllFourFiles) {
  test::ScratchDir dir;
  test::writeText(dir / "f.csv", "x");
  ClassifyReport r;
  r.descriptor = "cvfh";
  r.dimension = 308;
  r.model_classes = {"apple", "lime"};
  r.rows = {{"a,1.pcd", "apple", "apple", 1.0, "apple"},
            {"b.pcd", "lime", "apple", 1.0, "apple"},
            {"c.pcd", "", "unknown", 0.25, "lime"}};
  r.inputs = {{"features", fileIdentity(dir / "f.csv")}};
  const auto m = scoreReport(r);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->samples, 2u);
  writeClassifyOutputs(dir.path(), r, m);
  EXPECT_EQ(test::readText(dir / "predictions.csv"),
            "id,label,predicted,score,svm_class\n\"a,1.pcd\",apple,apple,1,apple\nb.pcd,lime,apple,1,apple\n"
            "c.pcd,,unknown,0.25,lime\n");
  const auto j = nlohmann::json::parse(test::readText(dir / "metrics.json"));
  EXPECT_EQ(j["unlabelled_rows"], 1);
  EXPECT_EQ(j["inputs"]["features"]["size"], 1);
  EXPECT_EQ(j["confusion"]["matrix"], nlohmann::json::parse("[[1,0],[1,0]]"));
  EXPECT_NE(test::readText(dir / "table.md").find("| Apple vs. all | 100% | 50.00% | 50.00% | 0.67 |"),
            std::string::npos);
  const io::RasterImage png = io::readPng(dir / "confusion.png", io::PngTarget::kRgb8);
  EXPECT_GT(png.width, 0u);
  r.rows = {{"c.pcd", "", "lime", 1.0}};
  EXPECT_FALSE(scoreReport(r));
}

TEST(ClassificationMetrics, AnUnknownPredictionIsAFalseNegativeOfItsClassAndNobodysFalsePositive) {
  const auto m = scoreClassification({"a", "b"}, {"a", "a", "b", "b"}, {"a", "unknown", "b", "unknown"});
  EXPECT_EQ(m.samples, 4u);
  EXPECT_EQ(m.confusion, (std::vector<std::vector<std::size_t>>{{1, 0}, {0, 1}}));
  for (const auto& s : m.per_class) {
    EXPECT_EQ(s.tp, 1u);
    EXPECT_EQ(s.fn, 1u);
    EXPECT_EQ(s.fp, 0u);
    EXPECT_EQ(s.rejected, 1u);
    EXPECT_DOUBLE_EQ(s.recall, 0.5);
    EXPECT_DOUBLE_EQ(s.precision, 1.0);
  }
  EXPECT_EQ(m.macro.classes, 2u);  // unknown is no class of its own
  EXPECT_DOUBLE_EQ(m.overall_accuracy, 0.5);
  EXPECT_EQ(toJson(m)["per_class"][0]["rejected"], 1);
}

}  // namespace
}  // namespace ccvfh::evaluate
