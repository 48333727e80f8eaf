// ccvfh-train on generated Gaussian blobs: training, refusals with exit 2, the split mode.
#include <gtest/gtest.h>

#include "../../lib/learn/blobs.hpp"
#include "io/feature_table.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

std::string q(const std::filesystem::path& p) { return shellQuote(p.string()); }

const char* kSmallGrid = " --c-grid 1,10 --gamma-grid 0.5,1 --folds 3";

TEST(CcvfhTrain, TrainsAndIsByteIdenticalWhateverTheJobs) {
  ScratchDir dir;
  io::writeFeatureTable(dir / "f.csv", learn::testing::blobs(3, 20, 6, 5.0, 1));
  auto a = runTool("ccvfh-train", q(dir / "f.csv") + " --output " + q(dir / "a.yml") + kSmallGrid + " --jobs 1 --seed 4");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("<- chosen"), std::string::npos) << a.err;  // the grid is logged
  auto b = runTool("ccvfh-train", q(dir / "f.csv") + " --output " + q(dir / "b.yml") + kSmallGrid + " --jobs 2 --seed 4");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string model = test::readText(dir / "a.yml");
  EXPECT_EQ(model, test::readText(dir / "b.yml"));
  EXPECT_NE(model.find("opencv_ml_svm"), std::string::npos);
  EXPECT_NE(model.find("fold_scores"), std::string::npos);
  EXPECT_NE(model.find("standardise"), std::string::npos);
}

TEST(CcvfhTrain, RefusesWithExit2AndOneLine) {
  ScratchDir dir;
  auto t = learn::testing::blobs(2, 10, 4, 5.0, 1);
  io::writeFeatureTable(dir / "f.csv", t);
  struct Case { std::string args, expect; };
  const Case cases[] = {
      {" --expect-descriptor color-cvfh", "expected color-cvfh"},
      {" --expect-dimension 500", "expected 500"},
      {" --expect-parameters '{\"normal_radius\":0.05}'", "differ"},
      {" --kernel poly", "--kernel"},
      {" --folds 1", "--folds"},
      {" --c-grid 0", "--c-grid"},
      {" --column-weights 0:1", "FIRST:LAST=W"},
      {" --column-weights 3:1=2", "--column-weights"},
      {" --column-weights 0:1=0", "> 0"},
      {" --column-weights 2:4=2", "reaches column 4"},  // 4 columns: 0..3
  };
  for (const auto& c : cases) {
    const auto r = runTool("ccvfh-train", q(dir / "f.csv") + " --output " + q(dir / "m.yml") + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.yml"));
  }
  t.labels[2] = "";
  io::writeFeatureTable(dir / "u.csv", t);
  auto r = runTool("ccvfh-train", q(dir / "u.csv") + " --output " + q(dir / "m.yml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no label"), std::string::npos) << r.err;
  test::writeText(dir / "n.csv", "id,label,cvfh_000\na,x,1\nb,y,nan\n");
  r = runTool("ccvfh-train", q(dir / "n.csv") + " --output " + q(dir / "m.yml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
}

TEST(CcvfhTrain, SplitsPerClassWithASeed) {
  ScratchDir dir;
  io::writeFeatureTable(dir / "all.csv", learn::testing::blobs(3, 8, 4, 5.0, 1));
  const std::string base = "split " + q(dir / "all.csv") + " --train-per-class 6 --seed 2 --output-train ";
  auto r = runTool("ccvfh-train", base + q(dir / "tr.csv") + " --output-test " + q(dir / "te.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto tr = io::readFeatureTable(dir / "tr.csv"), te = io::readFeatureTable(dir / "te.csv");
  EXPECT_EQ(tr.rows(), 18u);
  EXPECT_EQ(te.rows(), 6u);
  EXPECT_EQ(tr.parameters, te.parameters);  // the sidecar travels with both parts
  r = runTool("ccvfh-train", base + q(dir / "tr2.csv") + " --output-test " + q(dir / "te2.csv"));
  EXPECT_EQ(test::readText(dir / "tr.csv"), test::readText(dir / "tr2.csv"));
  r = runTool("ccvfh-train", "split " + q(dir / "all.csv") + " --train-per-class 8 --output-train " + q(dir / "x.csv") +
                                 " --output-test " + q(dir / "y.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

}  // namespace
}  // namespace ccvfh
