#include <string>

#include <spdlog/spdlog.h>

#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "learn/data_split.hpp"
#include "tool_runner.hpp"
#include "train_commands.hpp"

namespace ccvfh::tools {

int runSplit(int argc, char** argv) {
  CLI::App app{"Split labelled features per class into a training and a test set (seeded).\n"
               "Example (paper Table I, 630 of 840 per class): ccvfh-train split all.csv --train-per-class 630 "
               "--seed 1 --output-train train.csv --output-test test.csv",
               "ccvfh-train split"};
  addCommonOptions(app);
  learn::SplitOptions opt;
  std::string features, train, test;
  app.add_option("FEATURES.csv", features, "Labelled features (with its .json sidecar)")->required();
  app.add_option("--train-fraction", opt.train_fraction, "Share of each class for training")->capture_default_str();
  app.add_option("--train-per-class", opt.train_per_class, "Rows of each class for training (overrides the fraction)");
  app.add_option("--seed", opt.seed, "Seed of the per-class shuffle")->capture_default_str();
  app.add_option("--output-train", train, "Training part")->required();
  app.add_option("--output-test", test, "Test part")->required();
  return runTool(app, argc, argv, [&] {
    opt.check();
    if (train == test) throw io::InputError("--output-train and --output-test must differ");
    const io::FeatureTable t = io::readFeatureTable(features);
    const auto in_train = learn::stratifiedSplit(t.labels, opt, features);
    const nlohmann::json origin = {{"source", features}, {"seed", opt.seed}};
    auto side = [&](const char* part) {
      nlohmann::json s = {{"split", origin}};
      s["split"]["part"] = part;
      if (opt.train_per_class) s["split"]["train_per_class"] = *opt.train_per_class;
      else s["split"]["train_fraction"] = opt.train_fraction;
      return s;
    };
    const io::FeatureTable a = learn::selectRows(t, in_train, true), b = learn::selectRows(t, in_train, false);
    io::writeFeatureTables({{train, &a, side("train")}, {test, &b, side("test")}});
    spdlog::info("{} rows -> {} train ({}), {} test ({})", t.rows(), a.rows(), train, b.rows(), test);
    return 0;
  });
}

}  // namespace ccvfh::tools
