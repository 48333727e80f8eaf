// ccvfh-train: features.csv (labelled) -> model.yml, `ccvfh-train split` for the seeded
// per-class train/test split, `ccvfh-train cells` for a slice of the grid search. The modes are
// dispatched by hand rather than as CLI11 subcommands: training takes a positional
// FEATURES.csv, which would shadow a subcommand name.
#include <cstring>

#include "train_commands.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "split") == 0) return ccvfh::tools::runSplit(argc - 1, argv + 1);
  if (argc > 1 && std::strcmp(argv[1], "cells") == 0) return ccvfh::tools::runCells(argc - 1, argv + 1);
  return ccvfh::tools::runTrain(argc, argv);
}
