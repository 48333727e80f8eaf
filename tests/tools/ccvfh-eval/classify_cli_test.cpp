// ccvfh-eval classify and compare on generated Gaussian blobs.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../../lib/learn/blobs.hpp"
#include "io/feature_table.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

std::string q(const std::filesystem::path& p) { return shellQuote(p.string()); }

class CcvfhEvalClassify : public ::testing::Test {
 protected:
  void SetUp() override {
    io::writeFeatureTable(dir / "train.csv", learn::testing::blobs(3, 20, 6, 8.0, 1));
    io::writeFeatureTable(dir / "test.csv", learn::testing::blobs(3, 10, 6, 8.0, 2));
    const auto r = runTool("ccvfh-train", q(dir / "train.csv") + " --output " + q(dir / "model.yml") +
                                              " --c-grid 1,10 --gamma-grid 1 --folds 3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ScratchDir dir;
};

TEST_F(CcvfhEvalClassify, WritesPredictionsMetricsTableAndImage) {
  const auto r = runTool("ccvfh-eval", "classify --model " + q(dir / "model.yml") + " " + q(dir / "test.csv") +
                                           " --output " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"predictions.csv", "metrics.json", "table.md", "confusion.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  EXPECT_EQ(test::readText(dir / "out/predictions.csv").substr(0, 35), "id,label,predicted,score,svm_class\n");
  const auto m = nlohmann::json::parse(test::readText(dir / "out/metrics.json"));
  EXPECT_EQ(m["samples"], 30);
  EXPECT_GE(m["overall_accuracy"].get<double>(), 0.95);  // well separated blobs
  EXPECT_EQ(m["per_class"].size(), 3u);
  EXPECT_EQ(m["inputs"]["features"]["size"], std::filesystem::file_size(dir / "test.csv"));
  EXPECT_NE(test::readText(dir / "out/table.md").find("Class0 vs. all"), std::string::npos);

  // Two runs of the same inputs side by side, with the paper's Table I columns.
  const auto c = runTool("ccvfh-eval", "compare " + q(dir / "out/metrics.json") + " " + q(dir / "out/metrics.json") +
                                           " --names CVFH,Color-CVFH --paper table1 --output " + q(dir / "cmp"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string md = test::readText(dir / "cmp/comparison.md");
  EXPECT_NE(md.find("Color-CVFH Recall"), std::string::npos) << md;
  EXPECT_NE(md.find("| Lime vs. all | - | - | - | - | - | - | - | - | 14.76% |"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir / "cmp/comparison.csv"));
}

// The cache beside the model (learn/svm_model_cache.hpp) is all classify reads of it: without the
// module that parses model.yml (libccvfh_learn_opencv.so), a model with its cache still
// classifies, to the same predictions as the text; one without it is one line and exit 2.
TEST_F(CcvfhEvalClassify, AModelWithItsCacheNeedsNoOpenCvModule) {
  io::FeatureTable unlabelled = learn::testing::blobs(3, 10, 6, 8.0, 2);
  for (auto& l : unlabelled.labels) l.clear();  // predictions only: no confusion matrix to draw
  io::writeFeatureTable(dir / "rows.csv", unlabelled);
  const std::string args = "classify -q --model " + q(dir / "model.yml") + " " + q(dir / "rows.csv") + " --output ";
  ASSERT_TRUE(std::filesystem::exists(dir / "model.yml.cbor"));
  std::filesystem::create_directories(dir / "no-modules");
  ::setenv("CCVFH_MODULE_DIR", (dir / "no-modules").c_str(), 1);
  const auto cached = runTool("ccvfh-eval", args + q(dir / "cached"));
  ASSERT_EQ(cached.exit_code, 0) << cached.err;
  std::filesystem::remove(dir / "model.yml.cbor");
  const auto without = runTool("ccvfh-eval", args + q(dir / "without"));
  EXPECT_EQ(without.exit_code, 2) << without.err;
  EXPECT_NE(without.err.find("libccvfh_learn_opencv.so"), std::string::npos) << without.err;
  EXPECT_EQ(std::count(without.err.begin(), without.err.end(), '\n'), 1) << without.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "without"));
  ::setenv("CCVFH_MODULE_DIR", CCVFH_TOOL_DIR, 1);
  const auto parsed = runTool("ccvfh-eval", args + q(dir / "parsed"));
  ASSERT_EQ(parsed.exit_code, 0) << parsed.err;
  EXPECT_EQ(test::readText(dir / "cached/predictions.csv"), test::readText(dir / "parsed/predictions.csv"));
}

TEST_F(CcvfhEvalClassify, RefusesFeaturesOfAnotherDescriptorWithExit2) {
  io::writeFeatureTable(dir / "vfh.csv", learn::testing::blobs(3, 5, 6, 8.0, 2, "vfh"));
  auto r = runTool("ccvfh-eval", "classify --model " + q(dir / "model.yml") + " " + q(dir / "vfh.csv") + " --output " +
                                     q(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("trained on cvfh"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/predictions.csv"));
  auto other = learn::testing::blobs(3, 5, 6, 8.0, 2);
  other.parameters["normal_radius"] = 0.05;
  io::writeFeatureTable(dir / "p.csv", other);
  r = runTool("ccvfh-eval", "classify --model " + q(dir / "model.yml") + " " + q(dir / "p.csv") + " --output " +
                                q(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("parameters"), std::string::npos) << r.err;
  test::writeText(dir / "bad.yml", "%YAML:1.0\n---\nx: 1\n");
  r = runTool("ccvfh-eval", "classify --model " + q(dir / "bad.yml") + " " + q(dir / "test.csv") + " --output " +
                                q(dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(CcvfhEvalClassify, UnlabelledRowsArePredictedNotScored) {
  auto t = learn::testing::blobs(3, 4, 6, 8.0, 3);
  for (auto& l : t.labels) l.clear();
  io::writeFeatureTable(dir / "u.csv", t);
  const auto r = runTool("ccvfh-eval", "classify --model " + q(dir / "model.yml") + " " + q(dir / "u.csv") +
                                           " --output " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("predictions only"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/predictions.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/metrics.json"));
}

TEST_F(CcvfhEvalClassify, UnknownTestLabelsCountAsErrors) {
  auto t = learn::testing::blobs(3, 4, 6, 8.0, 3);
  t.labels[0] = "durian";
  io::writeFeatureTable(dir / "k.csv", t);
  const auto r = runTool("ccvfh-eval", "classify --model " + q(dir / "model.yml") + " " + q(dir / "k.csv") +
                                           " --output " + q(dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = nlohmann::json::parse(test::readText(dir / "out/metrics.json"));
  EXPECT_EQ(m["unknown_labels"], nlohmann::json::parse("[\"durian\"]"));
  EXPECT_EQ(m["per_class"][3]["fn"], 1);
  EXPECT_LT(m["overall_accuracy"].get<double>(), 1.0);
}

}  // namespace
}  // namespace ccvfh
