// ccvfh-eval score: metrics from predictions.csv files made by different models, as in a
// cross-validation where every fold has its own model (scripts/scenes-table.sh).
#include <memory>
#include <set>

#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/classification_report.hpp"
#include "grasp/predictions.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {

EvalCommand addScoreCommand(CLI::App& parent) {
  struct Args { std::vector<std::string> predictions; std::string descriptor, output; };
  auto a = std::make_shared<Args>();
  EvalCommand c;
  c.app = parent.add_subcommand("score", "Score the labelled rows of several predictions.csv files together (folds)");
  c.app->add_option("PREDICTIONS.csv", a->predictions, "predictions.csv files from ccvfh-eval classify")->required();
  c.app->add_option("--descriptor", a->descriptor, "descriptor name for the report")->required();
  c.app->add_option("--output", a->output, "Folder for predictions.csv, metrics.json, table.md, confusion.png")->required();
  c.run = [a] {
    evaluate::ClassifyReport r;
    r.descriptor = a->descriptor;
    std::set<std::string> ids, classes;
    for (const auto& file : a->predictions) {
      r.inputs["predictions"].push_back(evaluate::fileIdentity(file));
      for (const auto& p : grasp::readPredictions(file)) {
        if (!ids.insert(p.id).second)
          throw io::InputError(file, "line " + std::to_string(p.line) + ": object " + p.id + " is also in an earlier file",
                               "each object belongs to one fold");
        r.rows.push_back({p.id, p.label, p.predicted, p.score.value_or(0.0), p.svm_class});
        if (p.predicted != io::kUnknownLabel) classes.insert(p.predicted);  // a rejection, no class
      }
    }
    r.model_classes.assign(classes.begin(), classes.end());
    const auto metrics = evaluate::scoreReport(r);
    if (!metrics) throw io::InputError("no row of " + a->predictions.front() + " ... is labelled: nothing to score");
    evaluate::writeClassifyOutputs(a->output, r, metrics);
    spdlog::info("{} rows from {} files, overall accuracy {:.4f}, macro F1 {:.4f}; wrote {} in {:.2f} s", metrics->samples,
                 a->predictions.size(), metrics->overall_accuracy, metrics->macro.f1, a->output, elapsedSeconds());
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
