#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/shard.hpp"
#include "learn/grid_cells.hpp"
#include "learn/svm_classifier.hpp"
#include "progress_bar.hpp"
#include "tool_runner.hpp"
#include "train_commands.hpp"

namespace ccvfh::tools {
namespace {

// --expect-parameters takes inline JSON or @FILE (e.g. @features.csv.json, whose "parameters"
// key is used when present).
nlohmann::json parseExpectedParameters(const std::string& s) {
  nlohmann::json j;
  if (!s.empty() && s[0] == '@') {
    j = io::readJsonFile(s.substr(1));
    if (j.is_object() && j.contains("parameters")) j = j["parameters"];
  } else {
    j = nlohmann::json::parse(s, nullptr, false);
    if (j.is_discarded()) throw io::InputError("--expect-parameters is not valid JSON: " + s);
  }
  return j;
}

void logCrossValidation(const learn::SvmClassifier& m) {
  const auto& cvr = m.cross_validation;
  for (std::size_t i = 0; i < cvr.grid.size(); ++i) {
    const auto& p = cvr.grid[i];
    std::string folds;
    for (double s : p.fold_scores) folds += fmt::format(" {:.4f}", s);
    spdlog::info("C={:g} gamma={:g} ({:g}/dim): folds{} mean {:.4f}{}", p.c, p.gamma, p.gamma_factor, folds,
                 p.mean_score, i == cvr.chosen ? "  <- chosen" : "");
  }
}

// The grid-search options, shared by training and `cells` (a cell part must be made with
// exactly the options of the fit that reads it).
struct TrainFlags {
  learn::TrainOptions opt;
  std::string features, kernel = "rbf", weights = "auto", expect_parameters;
  std::vector<std::string> column_weights;
};

void addTrainOptions(CLI::App& app, TrainFlags& f) {
  learn::TrainOptions& opt = f.opt;
  app.add_option("FEATURES.csv", f.features, "Labelled features (with its .json sidecar)")->required();
  app.add_option("--seed", opt.seed, "Seed of the cross-validation folds")->capture_default_str();
  app.add_option("--kernel", f.kernel, "rbf or linear")->capture_default_str();
  app.add_option("--folds", opt.folds, "Cross-validation folds")->capture_default_str();
  app.add_option("--c-grid", opt.c_grid, "C values tried, comma separated")->delimiter(',')->capture_default_str();
  app.add_option("--gamma-grid", opt.gamma_grid, "RBF gamma values tried, in units of 1/dimension")
      ->delimiter(',')->capture_default_str();
  app.add_option("--class-weights", f.weights, "auto (n / (classes x n_c)) or none")->capture_default_str();
  app.add_option("--column-weights", f.column_weights,
                 "FIRST:LAST=W (0-based, inclusive): multiply those standardised columns by W, e.g. 0:191=0.5 halves "
                 "Color-CVFH's colour part in the kernel's distance");
  app.add_option("--jobs", opt.jobs, "Threads for the grid search (results do not depend on it)")
      ->capture_default_str();
  app.add_option("--reject-below", opt.reject_below,
                 "The model's default rejection: ccvfh-eval classify predicts unknown below this novelty score "
                 "(0: never; default 0.01, or 0 when rows labelled unknown train a background class)");
  app.add_option("--novelty-neighbours", opt.novelty.neighbours, "k of the novelty score (mean distance to k nearest)")
      ->capture_default_str();
  app.add_option("--novelty-reference", opt.novelty.max_reference, "Training rows kept per class for the novelty score")
      ->capture_default_str();
  app.add_option("--expect-descriptor", opt.expect_descriptor, "Refuse features of another descriptor");
  app.add_option("--expect-dimension", opt.expect_dimension, "Refuse features of another dimension");
  app.add_option("--expect-parameters", f.expect_parameters, "Refuse other descriptor parameters (JSON or @FILE)");
}

learn::TrainOptions resolved(const TrainFlags& f) {
  learn::TrainOptions opt = f.opt;
  opt.kernel = learn::parseKernel(f.kernel);
  if (f.weights != "auto" && f.weights != "none") throw io::InputError("--class-weights must be auto or none");
  opt.class_weights = f.weights == "auto" ? learn::ClassWeights::Auto : learn::ClassWeights::None;
  if (!f.expect_parameters.empty()) opt.expect_parameters = parseExpectedParameters(f.expect_parameters);
  for (const std::string& w : f.column_weights) opt.column_weights.push_back(learn::parseColumnWeight(w));
  opt.check();
  return opt;
}

}  // namespace

int runTrain(int argc, char** argv) {
  CLI::App app{"Train the multi-class SVM on labelled features (seeded stratified k-fold grid search).\n"
               "Example: ccvfh-train train.csv --output model.yml --seed 1 --jobs 2\n"
               "Split mode: ccvfh-train split FEATURES.csv --output-train train.csv --output-test test.csv\n"
               "On a cluster: ccvfh-train cells train.csv --shard I/N --output cells-I.json, then\n"
               "              ccvfh-train train.csv --cell-scores cells-*.json --output model.yml",
               "ccvfh-train"};
  addCommonOptions(app);
  TrainFlags flags;
  std::string output;
  std::vector<std::filesystem::path> cell_parts;
  addTrainOptions(app, flags);
  app.add_option("--output", output, "Model file (.yml/.yaml or .json)")->required();
  app.add_option("--cell-scores", cell_parts, "Grid-search scores from `ccvfh-train cells` parts (every cell once): "
                                             "fit without running the grid search again");
  return runTool(app, argc, argv, [&] {
    const learn::TrainOptions opt = resolved(flags);
    const io::FeatureTable table = io::readFeatureTable(flags.features);
    std::vector<double> scores;  // read first: a bad part is the only line printed
    if (!cell_parts.empty()) scores = learn::readCellScores(cell_parts, table, opt);
    spdlog::info("{}: {} rows of {} ({} bins)", flags.features, table.rows(), table.descriptor, table.dimension);
    learn::SvmClassifier model;
    {
      ProgressBar bar("cross-validation");
      model = learn::trainClassifier(table, opt, flags.features, bar.callback(), cell_parts.empty() ? nullptr : &scores);
    }
    for (std::size_t c = 0; c < model.classes.size(); ++c)
      spdlog::info("class {} {}: {} rows, weight {:g}", c, model.classes[c], model.class_counts[c],
                   model.class_weights.empty() ? 1.0 : model.class_weights[c]);
    logCrossValidation(model);
    learn::saveClassifier(output, model);
    spdlog::info("wrote {} ({} kernel, C={:g}, gamma={:g}, {} support vectors) in {:.2f} s", output,
                 learn::kernelName(model.kernel), model.c, model.gamma, model.decision.sv_count,
                 elapsedSeconds());
    return 0;
  });
}

int runCells(int argc, char** argv) {
  CLI::App app{"Score a slice of the grid search's (C, gamma, fold) cells into a part file, for a cluster job.\n"
               "Example: ccvfh-train cells train.csv --shard 0/9 --seed 1 --output cells-0.json\n"
               "Then:    ccvfh-train train.csv --seed 1 --cell-scores cells-*.json --output model.yml\n"
               "--shard K/CELLS scores cell K alone (CELLS = C values x gamma values x folds, 27 by default)",
               "ccvfh-train cells"};
  addCommonOptions(app);
  TrainFlags flags;
  std::string output, shard;
  addTrainOptions(app, flags);
  app.add_option("--shard", shard, "I/N: the I-th of N contiguous slices of the cells (0-based)")->required();
  app.add_option("--output", output, "Part file (JSON) with the cells' scores")->required();
  return runTool(app, argc, argv, [&] {
    const learn::TrainOptions opt = resolved(flags);
    const io::Shard part = io::parseShard(shard);
    const io::FeatureTable table = io::readFeatureTable(flags.features);
    nlohmann::json j;
    {
      ProgressBar bar("cells");
      j = learn::scoreCellPart(table, opt, flags.features, part, bar.callback());
    }
    io::writeJsonFile(output, j);
    spdlog::info("wrote {} ({} of {} cells) in {:.2f} s", output, j["scores"].size(), j["cells"].get<std::size_t>(),
                 elapsedSeconds());
    return 0;
  });
}

}  // namespace ccvfh::tools
