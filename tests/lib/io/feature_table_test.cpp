#include "io/feature_table.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/test_support.hpp"

namespace ccvfh::io {
namespace {
using test::ScratchDir;
using test::readText;
using test::writeText;

TEST(FeatureTable, RoundTripsExactly) {
  ScratchDir dir;
  FeatureTable t;
  t.descriptor = "color-cvfh";
  t.parameters = {{"normal_radius", 0.02}};
  t.addRow("a.pcd", "apple", {0.1f, 1.0f / 3.0f, 0.0f});
  t.addRow("b,c.pcd#2", "", {1e-7f, 2.5f, 100.0f});
  writeFeatureTable(dir / "f.csv", t);
  const FeatureTable r = readFeatureTable(dir / "f.csv");
  EXPECT_EQ(r.descriptor, "color-cvfh");
  ASSERT_EQ(r.rows(), 2u);
  EXPECT_EQ(r.ids[1], "b,c.pcd#2");
  EXPECT_EQ(r.labels[1], "");
  EXPECT_EQ(r.values, t.values);
  EXPECT_EQ(r.parameters["normal_radius"], 0.02);
  EXPECT_EQ(readText(dir / "f.csv").substr(0, 36), "id,label,color_cvfh_000,color_cvfh_0");
}

TEST(FeatureTable, TablesWrittenTogetherAreAllOrNone) {
  ScratchDir dir;
  FeatureTable a, b;
  a.descriptor = b.descriptor = "cvfh";
  a.addRow("a.pcd", "apple", {0.5f, 0.5f});
  b.addRow("b.pcd", "lime", {0.25f, 0.75f});
  // The second table cannot be written (its folder does not exist): the first must not appear.
  EXPECT_THROW(writeFeatureTables({{dir / "train.csv", &a, {{"split", "train"}}},
                                   {dir / "missing" / "test.csv", &b, {{"split", "test"}}}}),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "train.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "train.csv.json"));
  writeFeatureTables({{dir / "train.csv", &a, {{"split", "train"}}}, {dir / "test.csv", &b, {{"split", "test"}}}});
  EXPECT_EQ(readFeatureTable(dir / "test.csv").ids, b.ids);
  EXPECT_EQ(readFeatureTable(dir / "train.csv").values, a.values);
  EXPECT_NE(readText(dir / "train.csv.json").find("\"split\": \"train\""), std::string::npos);
}

TEST(FeatureTable, RejectsBadFilesWithLineNumbers) {
  ScratchDir dir;
  const auto p = dir / "f.csv";
  struct Case { const char* text; const char* expect; };
  const Case cases[] = {
      {"", "empty"},
      {"name,label,x_000\n", "header"},
      {"id,label,cvfh_000,cvfh_001\na,b,1\n", "line 2"},
      {"id,label,cvfh_000\na,b,nan\n", "finite"},
      {"id,label,cvfh_000\na,b,one\n", "not a number"},
      {"id,label,cvfh_000,cvfh_005\n", "column 4"},
  };
  for (const auto& c : cases) {
    writeText(p, c.text);
    try {
      readFeatureTable(p);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
}

// Found by hand: a features file saved again by a spreadsheet ("UTF-8 CSV": byte-order mark,
// CRLF line ends) reads as the original.
TEST(FeatureTable, ReadsASpreadsheetsByteOrderMarkAndCrlf) {
  ScratchDir dir;
  writeText(dir / "f.csv", "\xEF\xBB\xBFid,label,cvfh_000,cvfh_001\r\na.pcd,apple,0.5,2\r\n");
  const FeatureTable t = readFeatureTable(dir / "f.csv");
  ASSERT_EQ(t.rows(), 1u);
  EXPECT_EQ(t.descriptor, "cvfh");
  EXPECT_EQ(t.labels[0], "apple");
  EXPECT_EQ(t.values[1], 2.0f);
}

TEST(FeatureTable, RejectsSidecarOfAnotherDescriptor) {
  ScratchDir dir;
  writeText(dir / "f.csv", "id,label,cvfh_000\na,b,1\n");
  writeText(dir / "f.csv.json", R"({"descriptor":"vfh","dimension":1})");
  EXPECT_THROW(readFeatureTable(dir / "f.csv"), InputError);
}

}  // namespace
}  // namespace ccvfh::io
