// ccvfh-eval end-to-end on a synthetic scene with its label PCD: every segment counts.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

std::string q(const fs::path& p) { return shellQuote(p.string()); }

class CcvfhEvalEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(runTool("ccvfh-synth", "-q scenes --count 1 --seed 4 --output " + q(dir / "scenes")).exit_code, 0);
    ASSERT_EQ(runTool("ccvfh-segment", "-q " + q(dir / "scenes" / "scene_000.pcd") + " --output " + q(dir / "seg"))
                  .exit_code, 0);
    ASSERT_EQ(runTool("ccvfh-dataset", "-q label-segments " + q(dir / "seg") + " --truth " +
                                           q(dir / "scenes" / "scene_000_labels.pcd") + " --scene-json " +
                                           q(dir / "scenes" / "scene_000.json") + " --output " + q(dir / "truth.csv"))
                  .exit_code, 0);
  }
  std::string run(const std::string& predictions) {
    test::writeText(dir / "p.csv", predictions);
    const auto r = runTool("ccvfh-eval", "-q end-to-end " + q(dir / "seg") + " --predictions " + q(dir / "p.csv") +
                                             " --scenes " + q(dir / "scenes") + " --thresholds 0,0.5 --output " +
                                             q(dir / "out"));
    last_exit = r.exit_code;
    return r.err;
  }
  ScratchDir dir;
  int last_exit = -1;
};

TEST_F(CcvfhEvalEndToEnd, MatchedSegmentsOfTheirClassAreTheOnlyTruePositives) {
  // truth.csv: id,label,... for every segment. Each matched segment predicted its own class,
  // with score 0.9, except the first, called unknown; and one unmatched extra claim, if any.
  const auto truth = test::readText(dir / "truth.csv");
  std::string predictions = "id,label,predicted,score,svm_class\n";
  std::size_t matched = 0, unmatched = 0, line_start = truth.find('\n') + 1;
  while (line_start < truth.size()) {
    const std::size_t end = truth.find('\n', line_start);
    const std::string row = truth.substr(line_start, end - line_start);
    line_start = end + 1;
    const std::string id = row.substr(0, row.find(','));
    const std::string label = row.substr(id.size() + 1, row.find(',', id.size() + 1) - id.size() - 1);
    if (label.empty()) {
      predictions += id + ",,cup,0.2,cup\n";  // a claim on no object: a false positive
      ++unmatched;
    } else if (matched++ == 0) {
      predictions += id + ",," + "unknown,0.1," + label + "\n";  // no claim
    } else {
      predictions += id + ",," + label + ",0.9," + label + "\n";
    }
  }
  ASSERT_GE(matched, 2u);
  const std::string err = run(predictions);
  ASSERT_EQ(last_exit, 0) << err;
  const auto m = nlohmann::json::parse(test::readText(dir / "out" / "metrics.json"));
  const auto scene = nlohmann::json::parse(test::readText(dir / "scenes" / "scene_000.json"));
  EXPECT_EQ(m["overall"]["labelled"], scene["objects"].size());  // every object of the scene is visible
  EXPECT_EQ(m["overall"]["tp"].get<std::size_t>(), matched - 1);
  EXPECT_EQ(m["overall"]["fp"].get<std::size_t>(), unmatched);
  EXPECT_EQ(m["segments"]["unknown"], 1);
  EXPECT_EQ(m["segments"]["unknown_matched"], 1);
  // The curve re-thresholds svm_class: at 0 nothing is unknown, the first segment counts again;
  // at 0.5 it is unknown (0.1), and so are the extra claims (0.2).
  ASSERT_EQ(m["curve"].size(), 2u);
  EXPECT_EQ(m["curve"][0]["unknown"], 0);
  EXPECT_DOUBLE_EQ(m["curve"][0]["recall"].get<double>(), double(matched) / scene["objects"].size());
  EXPECT_DOUBLE_EQ(m["curve"][1]["precision"].get<double>(), 1.0);
  EXPECT_EQ(m["curve"][1]["unknown"].get<std::size_t>(), 1 + unmatched);
  const auto out = test::readText(dir / "out" / "predictions.csv");
  EXPECT_EQ(out.rfind("id,predicted,score\n", 0), 0u);
}

TEST_F(CcvfhEvalEndToEnd, PredictionsOfAnotherRunOrNoTruthAreOneLineAndExit2) {
  std::string err = run("id,label,predicted,score\nother.pcd#1,,cup,1\n");
  EXPECT_EQ(last_exit, 2);
  EXPECT_NE(err.find("no segment of the scored scenes"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out" / "metrics.json"));
  const auto r = runTool("ccvfh-eval", "-q end-to-end " + q(dir / "seg") + " --predictions " + q(dir / "p.csv") +
                                           " --output " + q(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--boxes MAT or --scenes DIR"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ccvfh
