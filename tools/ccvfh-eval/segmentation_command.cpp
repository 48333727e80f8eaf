// ccvfh-eval segmentation: scores labels.pcd files against ground-truth label PCDs.
#include <vector>

#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/segmentation_metrics.hpp"
#include "io/cloud_io.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "output_file.hpp"

namespace ccvfh::tools {
namespace {
struct SegmentationArgs {
  std::vector<std::string> truth, labels;
  std::string output;
};
}  // namespace

EvalCommand addSegmentationCommand(CLI::App& parent) {
  auto args = std::make_shared<SegmentationArgs>();
  EvalCommand c;
  c.app = parent.add_subcommand(
      "segmentation",
      "Object-level F1 of segmentations (labels.pcd) against ground truth (mOSD labels: object = label/10 "
      "for labels >= 20).\nExample: ccvfh-eval segmentation --truth learn0.pcd --labels seg0/labels.pcd "
      "--output metrics.json");
  c.app->add_option("--truth", args->truth, "ground-truth PCD with a label field (repeat, one per scene)")
      ->required();
  c.app->add_option("--labels", args->labels, "labels.pcd from ccvfh-segment (same order as --truth)")
      ->required();
  c.app->add_option("--output", args->output, "metrics JSON (- for stdout)")->required();
  c.run = [args]() -> int {
    if (args->truth.size() != args->labels.size())
      throw io::InputError("give as many --labels as --truth (got " + std::to_string(args->labels.size()) +
                           " and " + std::to_string(args->truth.size()) + ")");
    std::vector<evaluate::ScoredScene> scenes;
    for (std::size_t i = 0; i < args->truth.size(); ++i) {
      evaluate::ScoredScene s{args->truth[i], args->labels[i], {}};
      s.score = evaluate::scoreSegmentation(io::loadLabels(args->truth[i]), io::loadLabels(args->labels[i]),
                                            args->truth[i], args->labels[i]);
      scenes.push_back(std::move(s));
    }
    const nlohmann::json j = evaluate::segmentationMetricsJson(scenes);
    writeOutput(args->output, io::jsonText(j));
    const auto& o = j["overall"];
    spdlog::info("{} scene(s): {} objects, {} segments, F1 {}", scenes.size(), o["objects"].get<std::size_t>(),
                 o["segments"].get<std::size_t>(), o["f1"].dump());
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
