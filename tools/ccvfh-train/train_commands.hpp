#pragma once
// ccvfh-train has three modes: training (the default), `split`, the per-class held-out split
// of the paper's Table I protocol, and `cells`, a slice of the grid search for a cluster job. Each fills its options struct here and calls lib/learn.
#include <CLI/CLI.hpp>

namespace ccvfh::tools {

int runTrain(int argc, char** argv);  // train_command.cpp
int runSplit(int argc, char** argv);  // split_command.cpp; argv[0] is "split"
int runCells(int argc, char** argv);  // train_command.cpp; argv[0] is "cells"

}  // namespace ccvfh::tools
