#include "learn/grid_cells.hpp"

#include <gtest/gtest.h>

#include "blobs.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "learn/svm_classifier.hpp"
#include "support/test_support.hpp"

namespace ccvfh::learn {
namespace grid_cells_test {  // named: the unity build puts this file beside svm_classifier_test
namespace {
namespace fs = std::filesystem;

TrainOptions grid() {
  TrainOptions o;
  o.c_grid = {1, 10};
  o.gamma_grid = {0.5, 1, 2};
  o.folds = 3;
  o.seed = 7;
  return o;
}

TEST(GridCells, CountIsGridTimesFolds) {
  EXPECT_EQ(gridCellCount(grid()), 18u);
  TrainOptions linear = grid();
  linear.kernel = Kernel::Linear;
  EXPECT_EQ(gridCellCount(linear), 6u);  // no gamma
}

// The cells' scores are the model's fold scores, in the model file's order (C, then gamma, then fold).
TEST(GridCells, ScoresAreTheGridSearchsFoldScores) {
  const auto t = testing::blobs(3, 15, 5, 1.5, 2);
  const SvmClassifier m = trainClassifier(t, grid(), "t.csv");
  const std::vector<double> cells = scoreGridCells(t, grid(), "t.csv", 0, gridCellCount(grid()));
  ASSERT_EQ(cells.size(), 18u);
  for (std::size_t i = 0; i < cells.size(); ++i)
    EXPECT_EQ(cells[i], m.cross_validation.grid[i / 3].fold_scores[i % 3]) << "cell " << i;
  // A slice is the same numbers.
  const std::vector<double> slice = scoreGridCells(t, grid(), "t.csv", 7, 11);
  EXPECT_EQ(slice, std::vector<double>(cells.begin() + 7, cells.begin() + 11));
}

TEST(GridCells, PartsReadBackIntoEveryCellOnce) {
  test::ScratchDir dir;
  const auto t = testing::blobs(3, 15, 5, 1.5, 2);
  std::vector<fs::path> parts;
  for (std::size_t i = 0; i < 4; ++i) {
    parts.push_back(dir / ("c" + std::to_string(i) + ".json"));
    io::writeJsonFile(parts.back(), scoreCellPart(t, grid(), "t.csv", {i, 4}));
  }
  EXPECT_EQ(readCellScores(parts, t, grid()), scoreGridCells(t, grid(), "t.csv", 0, 18));
  // Another table, other options, a part twice, a part missing: each refused.
  EXPECT_THROW(readCellScores(parts, testing::blobs(3, 15, 5, 1.5, 3), grid()), io::InputError);
  TrainOptions other = grid();
  other.seed = 8;
  EXPECT_THROW(readCellScores(parts, t, other), io::InputError);
  EXPECT_THROW(readCellScores({parts[0], parts[1], parts[1], parts[2], parts[3]}, t, grid()), io::InputError);
  try {
    readCellScores({parts[0], parts[2], parts[3]}, t, grid());
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 1/4 is missing"), std::string::npos) << e.what();
  }
}

// --jobs does not enter the settings: a part made with 2 threads serves a fit with 1.
TEST(GridCells, SettingsLeaveOutTheThreadCount) {
  const auto t = testing::blobs(2, 10, 4, 2.0, 1);
  TrainOptions two = grid();
  two.jobs = 2;
  EXPECT_EQ(gridSettings(t, grid()), gridSettings(t, two));
  TrainOptions weights = grid();
  weights.class_weights = ClassWeights::None;
  EXPECT_NE(gridSettings(t, grid()), gridSettings(t, weights));
}

}  // namespace
}  // namespace grid_cells_test
}  // namespace ccvfh::learn
