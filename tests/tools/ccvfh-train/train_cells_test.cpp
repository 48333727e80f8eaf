// ccvfh-train cells --shard I/N and --cell-scores: the grid search split into cluster jobs fits
// the same model.yml, byte for byte; parts that do not make up one run are refused (exit 2).
#include <gtest/gtest.h>

#include "../../lib/learn/blobs.hpp"
#include "io/feature_table.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace train_cells_test {  // named: the unity build puts this file beside the other CLI tests
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

std::string q(const fs::path& p) { return shellQuote(p.string()); }

const std::string kGrid = " --c-grid 1,10 --gamma-grid 0.5,1 --folds 3 --seed 4";  // 2 x 2 x 3 = 12 cells

std::string cellPart(const ScratchDir& dir, const std::string& shard, const std::string& name,
                     const std::string& grid = kGrid) {
  const auto r = runTool("ccvfh-train", "cells " + q(dir / "f.csv") + grid + " --shard " + shard + " --output " +
                                            q(dir / name));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return " " + q(dir / name);
}

TEST(CcvfhTrainCells, FitFromCellPartsIsByteIdenticalToOneProcess) {
  ScratchDir dir;
  io::writeFeatureTable(dir / "f.csv", learn::testing::blobs(3, 20, 6, 2.0, 1));
  ASSERT_EQ(runTool("ccvfh-train", q(dir / "f.csv") + kGrid + " --output " + q(dir / "whole.yml")).exit_code, 0);
  const std::string whole = test::readText(dir / "whole.yml");
  for (int n : {1, 3, 7, 12, 13}) {  // 12: one cell a part; 13: one part is empty
    std::string parts;
    for (int i = 0; i < n; ++i)
      parts += cellPart(dir, std::to_string(i) + "/" + std::to_string(n), "c" + std::to_string(i) + ".json");
    const fs::path model = dir / ("m" + std::to_string(n) + ".yml");
    const auto r = runTool("ccvfh-train", q(dir / "f.csv") + kGrid + " --cell-scores" + parts + " --output " + q(model));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(test::readText(model), whole) << "N = " << n;
  }
}

TEST(CcvfhTrainCells, RefusesPartsOfAnotherRunWithExit2AndNoModel) {
  ScratchDir dir;
  io::writeFeatureTable(dir / "f.csv", learn::testing::blobs(3, 20, 6, 2.0, 1));
  const std::string p0 = cellPart(dir, "0/3", "p0.json"), p1 = cellPart(dir, "1/3", "p1.json"),
                    p2 = cellPart(dir, "2/3", "p2.json");
  const std::string seed5 = cellPart(dir, "1/3", "seed5.json", " --c-grid 1,10 --gamma-grid 0.5,1 --folds 3 --seed 5");
  const std::string of4 = cellPart(dir, "1/4", "of4.json");
  io::writeFeatureTable(dir / "g.csv", learn::testing::blobs(3, 20, 6, 2.0, 2));
  const auto g = runTool("ccvfh-train", "cells " + q(dir / "g.csv") + kGrid + " --shard 1/3 --output " + q(dir / "g1.json"));
  ASSERT_EQ(g.exit_code, 0) << g.err;
  struct Case { std::string args, expect; };
  const Case cases[] = {
      {"cells " + q(dir / "f.csv") + kGrid + " --shard 3/2 --output " + q(dir / "bad.json"), "--shard 3/2"},
      {"cells " + q(dir / "f.csv") + kGrid + " --shard 0/0 --output " + q(dir / "bad.json"), "--shard 0/0"},
      {q(dir / "f.csv") + kGrid + " --cell-scores" + p0 + p2 + " --output " + q(dir / "bad.yml"), "shard 1/3 is missing"},
      {q(dir / "f.csv") + kGrid + " --cell-scores" + p0 + seed5 + p2 + " --output " + q(dir / "bad.yml"), "another run"},
      {q(dir / "f.csv") + kGrid + " --cell-scores" + p0 + " " + q(dir / "g1.json") + p2 + " --output " + q(dir / "bad.yml"),
       "another run"},
      {q(dir / "f.csv") + kGrid + " --cell-scores" + p0 + of4 + p2 + " --output " + q(dir / "bad.yml"), "of 3 shards"},
      {q(dir / "f.csv") + kGrid + " --cell-scores" + p0 + p1 + p1 + p2 + " --output " + q(dir / "bad.yml"), "given twice"},
      {q(dir / "f.csv") + kGrid + " --cell-scores" + p0 + " " + q(dir / "f.csv.json") + " --output " + q(dir / "bad.yml"),
       "not a cell-scores part"},
  };
  for (const Case& c : cases) {
    const auto r = runTool("ccvfh-train", c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "bad.yml")) << c.args;
    EXPECT_FALSE(fs::exists(dir / "bad.json")) << c.args;
  }
}

}  // namespace
}  // namespace train_cells_test
}  // namespace ccvfh
