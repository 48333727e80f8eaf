// Issue 14: a model trained on turntable captures alone recognises objects that a neighbour partly
// hides. The occluded objects are held-out captures (another seed: other frames and poses) cut the
// way `--partial-views` cuts (describe/partial_views.hpp: a side, 15 to 45 % of the object, hidden
// as by an object in front), so the test runs in seconds; the Table II scenes rarely occlude.
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace occluded_objects_test {
using ccvfh::test::runTool;
using ccvfh::test::ScratchDir;
using ccvfh::test::shellQuote;

std::string q(const std::filesystem::path& p) { return shellQuote(p.string()); }

struct Score {
  int rows = 0, correct = 0;
  std::map<std::string, int> rows_of, correct_of;
};

// predictions.csv (id,label,predicted,score): the rows of partial views only (ids <id>#view<k>).
Score scoreViews(const std::filesystem::path& predictions) {
  std::ifstream in(predictions);
  std::string line;
  std::getline(in, line);
  Score s;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string id, label, predicted;
    std::getline(row, id, ',');
    std::getline(row, label, ',');
    std::getline(row, predicted, ',');
    if (id.find("#view") == std::string::npos) continue;
    ++s.rows;
    ++s.rows_of[label];
    if (label == predicted) { ++s.correct; ++s.correct_of[label]; }
  }
  return s;
}

TEST(OccludedObjects, AreRecognisedByAModelTrainedOnCapturesAlone) {
  ScratchDir dir;
  const std::pair<const char*, std::string> steps[] = {
      {"ccvfh-synth", "-q objects --set table2 --clouds-per-category 30 --seed 1 --output " + q(dir / "captures")},
      {"ccvfh-synth", "-q objects --set table2 --clouds-per-category 12 --seed 7 --output " + q(dir / "held-out")},
      // Training: the captures and two partial views of each (the option issue 14's validation chose).
      {"ccvfh-describe", "-q " + q(dir / "captures/rgbd-dataset") + " --partial-views 2 --jobs 2 --output " +
                             q(dir / "train.csv")},
      {"ccvfh-train", "-q " + q(dir / "train.csv") + " --output " + q(dir / "model.yml")},
      {"ccvfh-describe", "-q " + q(dir / "held-out/rgbd-dataset") + " --partial-views 1 --jobs 2 --output " +
                             q(dir / "held-out.csv")},
      // Which class, among the known ones: a closed set (the novelty score rejects many partial
      // views of known objects, docs/scenes.md, "Every segment").
      {"ccvfh-eval", "classify --model " + q(dir / "model.yml") + " --reject-below 0 " + q(dir / "held-out.csv") +
                         " --output " + q(dir / "eval")},
  };
  for (const auto& step : steps) {
    const auto r = runTool(step.first, step.second);
    ASSERT_EQ(r.exit_code, 0) << step.first << " " << step.second << "\n" << r.err;
  }
  const Score s = scoreViews(dir / "eval/predictions.csv");
  ASSERT_GE(s.rows, 40);  // 12 held-out captures of each of the 4 classes, one occluded view each
  EXPECT_EQ(s.rows_of.size(), 4u);
  // 43 of 48 at the commit of this test; chance is a quarter.
  EXPECT_GE(s.correct, 0.85 * s.rows) << s.correct << " of " << s.rows;
  std::cout << "occluded captures recognised: " << s.correct << " of " << s.rows << "\n";  // the figure docs/scenes.md quotes
  for (const auto& [label, n] : s.rows_of)
    EXPECT_GE(s.correct_of.count(label) ? s.correct_of.at(label) : 0, n / 2) << label;
}

}  // namespace occluded_objects_test
