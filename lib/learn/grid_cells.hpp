#pragma once
// The grid search's cell scores as part files (`ccvfh-train cells --shard I/N`), and reading them
// back for the final fit (`ccvfh-train --cell-scores`). A part names the training table (a
// fingerprint of its content) and every option that changes a score; the fit refuses parts
// that disagree with its own. Format: docs/learn.md, "Grid search on a cluster".
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/feature_table.hpp"
#include "io/progress.hpp"
#include "io/shard.hpp"
#include "learn/train_options.hpp"

namespace ccvfh::learn {

// Everything that changes a cell's score: the table's fingerprint and the grid-search options.
nlohmann::json gridSettings(const io::FeatureTable& t, const TrainOptions& options);

// Scores cells shardRange(gridCellCount, shard) of the grid; the part file's JSON.
nlohmann::json scoreCellPart(const io::FeatureTable& t, const TrainOptions& options, const std::string& file,
                             const io::Shard& shard, const io::ProgressCallback& progress = {});

// One score per cell of the whole grid, from the parts (in any order). Throws InputError naming
// the part when one is unreadable, from other settings or another table, when a cell is given
// twice, or (naming the missing shard) when a cell is in no part.
std::vector<double> readCellScores(const std::vector<std::filesystem::path>& parts, const io::FeatureTable& t,
                                   const TrainOptions& options);

}  // namespace ccvfh::learn
