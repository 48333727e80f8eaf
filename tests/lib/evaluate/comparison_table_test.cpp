#include "evaluate/comparison_table.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"

namespace ccvfh::evaluate {
namespace {

TEST(Comparison, PaperTablesAreStoredAsPublished) {
  const PaperTable t1 = readPaperTable(CCVFH_PAPER_RESULTS, "table1");
  ASSERT_EQ(t1.rows.size(), 6u);
  EXPECT_EQ(t1.rows[4].first, "cereal_box");
  EXPECT_EQ(t1.rows[4].second, "Cereal box");
  ASSERT_EQ(t1.columns.size(), 2u);
  EXPECT_EQ(t1.columns[0].descriptor, "cvfh");
  EXPECT_DOUBLE_EQ(t1.columns[0].by_class.at("lime").recall, 0.1476);
  EXPECT_DOUBLE_EQ(t1.columns[0].by_class.at("tomato").f1, 0.63);
  EXPECT_DOUBLE_EQ(t1.columns[1].by_class.at("apple").precision, 1.0);
  const PaperTable t2 = readPaperTable(CCVFH_PAPER_RESULTS, "table2");
  EXPECT_DOUBLE_EQ(t2.columns[0].by_class.at("bottle0").precision, 0.6139);
  EXPECT_THROW(readPaperTable(CCVFH_PAPER_RESULTS, "table3"), io::InputError);
}

TEST(Comparison, SideBySideInThePapersLayout) {
  ComparisonColumn a, b;
  a.name = "CVFH";
  a.descriptor = "cvfh";
  a.by_class["cereal_box"] = {1, 1, 1, 1};
  a.by_class["apple"] = {0.5, 0.25, 0.75, 1.0 / 3.0};
  a.order = {"apple", "cereal_box"};
  b.name = "Color-CVFH";
  b.descriptor = "color-cvfh";
  b.by_class["apple"] = {1, 1, 1, 1};
  b.order = {"apple"};
  const auto plain = buildComparison({a, b}, std::nullopt);
  EXPECT_NE(plain.markdown.find("| | CVFH Recall | CVFH Precision | CVFH Accuracy | CVFH F1-score | Color-CVFH Recall"),
            std::string::npos) << plain.markdown;
  EXPECT_NE(plain.markdown.find("| Apple vs. all | 50.00% | 25.00% | 75.00% | 0.33 | 100% | 100% | 100% | 1 |"),
            std::string::npos) << plain.markdown;
  EXPECT_NE(plain.markdown.find("| Cereal box vs. all | 100% | 100% | 100% | 1 | - | - | - | - |"), std::string::npos);
  EXPECT_NE(plain.csv.find("Apple vs. all,0.5,0.25,0.75,0.3333333333333333,1,1,1,1\n"), std::string::npos) << plain.csv;
  const auto with_paper = buildComparison({a, b}, readPaperTable(CCVFH_PAPER_RESULTS, "table1"));
  // Paper row order first; "Apple" carries our numbers then the published 71.43% recall.
  EXPECT_EQ(with_paper.csv.substr(with_paper.csv.find('\n') + 1, 14), "Apple vs. all,");
  EXPECT_NE(with_paper.markdown.find("| 0.33 | 100% | 100% | 100% | 1 | 71.43% | 85.71% | 93.25% | 0.78 |"),
            std::string::npos) << with_paper.markdown;
  // The F1 table: one column per descriptor, ours then the paper's.
  EXPECT_EQ(plain.f1_markdown, "| F1 | CVFH | Color-CVFH |\n|---|---|---|\n| Apple | 0.33 | 1 |\n| Cereal box | 1 | - |\n");
  EXPECT_NE(with_paper.f1_markdown.find("| Apple | 0.33 | 1 | 0.78 | 1 |"), std::string::npos) << with_paper.f1_markdown;
  EXPECT_EQ(with_paper.f1_markdown.rfind("Published numbers: ", 0), 0u);
}

TEST(Comparison, OptionsAreChecked) {
  ComparisonOptions o;
  EXPECT_THROW(o.check(0), io::InputError);
  o.names = {"x"};
  EXPECT_THROW(o.check(2), io::InputError);
  o.names.clear();
  o.paper_table = "table9";
  EXPECT_THROW(o.check(1), io::InputError);
}

}  // namespace
}  // namespace ccvfh::evaluate
