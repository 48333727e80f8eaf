// ccvfh-eval classify: model + features -> predictions.csv, metrics.json, table.md, confusion.png.
#include <optional>

#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/classification_report.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "learn/svm_classifier.hpp"
#include "parse_watchdog.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {
namespace {

struct ClassifyArgs {
  std::string model, features, output;
  std::optional<double> reject_below;
};

int runClassify(const ClassifyArgs& a) {
  const learn::SvmClassifier model = [&] {
    ParseWatchdog watchdog("ccvfh-eval", a.model);
    return learn::loadClassifier(a.model);
  }();
  const io::FeatureTable table = io::readFeatureTable(a.features);
  model.checkCompatible(table, a.features);
  const double threshold = a.reject_below.value_or(model.reject_below);
  if (!(threshold >= 0 && threshold <= 1)) throw io::InputError("--reject-below must be a score in [0, 1]");
  const auto predictions = model.predict(table, threshold);
  evaluate::ClassifyReport r;
  r.descriptor = model.descriptor;
  r.dimension = model.dimension;
  r.model_classes = model.classes;
  r.inputs = {{"model", evaluate::fileIdentity(a.model, model.file_size, model.file_fnv1a64)},
              {"features", evaluate::fileIdentity(a.features)}};
  const auto& chosen = model.cross_validation.grid.at(model.cross_validation.chosen);
  r.model_summary = {{"kernel", learn::kernelName(model.kernel)}, {"C", model.c}, {"gamma", model.gamma},
                     {"cross_validation_score", chosen.mean_score}, {"reject_below", threshold}};
  std::size_t unlabelled = 0, unknown = 0;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    const auto& p = predictions[i];
    r.rows.push_back({table.ids[i], table.labels[i], p.unknown ? io::kUnknownLabel : model.classes[p.predicted], p.score,
                      model.classes[p.predicted]});
    unlabelled += table.labels[i].empty() || table.labels[i] == io::kUnknownLabel;
    unknown += p.unknown;
  }
  if (unknown) spdlog::info("{}: {} of {} rows are unknown (score below {:g}, or the background class)", a.features,
                            unknown, table.rows(), threshold);
  const auto metrics = evaluate::scoreReport(r);
  if (!metrics)
    spdlog::warn("{}: no row is labelled; wrote predictions only, no metrics", a.features);
  else if (unlabelled)
    spdlog::info("{}: {} rows without a class (unlabelled or unknown) are predicted but not scored", a.features,
                 unlabelled);
  if (metrics && metrics->classes.size() > model.classes.size())
    spdlog::warn("{}: {} test labels are not model classes; their rows count as errors", a.features,
                 metrics->classes.size() - model.classes.size());
  evaluate::writeClassifyOutputs(a.output, r, metrics);
  if (metrics)
    spdlog::info("{} rows, overall accuracy {:.4f}, macro F1 {:.4f}; wrote {} in {:.2f} s", metrics->samples,
                 metrics->overall_accuracy, metrics->macro.f1, a.output, elapsedSeconds());
  return 0;
}

}  // namespace

EvalCommand addClassifyCommand(CLI::App& parent) {
  auto args = std::make_shared<ClassifyArgs>();
  EvalCommand c;
  c.app = parent.add_subcommand("classify", "Predict with a model and score the labelled rows (paper eq. 5-8)");
  c.app->add_option("--model", args->model, "model.yml from ccvfh-train")->required();
  c.app->add_option("FEATURES.csv", args->features, "Features of the test objects (labels optional)")->required();
  c.app->add_option("--output", args->output, "Folder for predictions.csv, metrics.json, table.md, confusion.png")
      ->required();
  c.app->add_option("--reject-below", args->reject_below,
                    "Predict unknown below this novelty score (the score column; default: the model's, set by "
                    "ccvfh-train --reject-below; 0: a closed set, never unknown)");
  c.run = [args] { return runClassify(*args); };
  return c;
}

}  // namespace ccvfh::tools
