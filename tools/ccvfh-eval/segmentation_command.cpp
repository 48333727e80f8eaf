// ccvfh-eval segmentation: scores labels.pcd files against ground-truth label PCDs.
#include <string>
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
  std::string groups;
};

// One line per group that holds a scene, for reading off the terminal; metrics JSON holds every group.
void logGroups(const nlohmann::json& overall, const nlohmann::json& groups) {
  spdlog::info("{:<12} {:>6} {:>7} {:>8} {:>5} {:>7} {:>6} {:>9} {:>6} {:>8}", "group", "scenes", "objects", "segments",
               "found", "correct", "recall", "precision", "F1", "mean IoU");
  auto fixed = [](const nlohmann::json& x) { return x.is_null() ? std::string("-") : fmt::format("{:.3f}", x.get<double>()); };
  auto row = [&](const std::string& name, const nlohmann::json& g) {
    spdlog::info("{:<12} {:>6} {:>7} {:>8} {:>5} {:>7} {:>6} {:>9} {:>6} {:>8}", name,
                 g["scenes"].get<std::size_t>(), g["objects"].get<std::size_t>(), g["segments"].get<std::size_t>(),
                 g["objects_found"].get<std::size_t>(), g["correct_segments"].get<std::size_t>(), fixed(g["recall"]),
                 fixed(g["precision"]), fixed(g["f1"]), fixed(g["mean_best_iou"]));
  };
  row("all", overall);
  for (const auto& g : groups)
    if (g["scenes"].get<std::size_t>() > 0) row(g["name"].get<std::string>(), g);
}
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
  c.app->add_option("--groups", args->groups,
                    "per-group figures: mosd-learn, mosd-test, or a file of lines 'NAME FIRST LAST' (scene numbers = "
                    "the digits ending each --truth file name)");
  c.run = [args]() -> int {
    if (args->truth.size() != args->labels.size())
      throw io::InputError("give as many --labels as --truth (got " + std::to_string(args->labels.size()) +
                           " and " + std::to_string(args->truth.size()) + ")");
    const std::vector<evaluate::SceneGroup> groups =
        args->groups.empty() ? std::vector<evaluate::SceneGroup>{} : evaluate::sceneGroups(args->groups);
    std::vector<evaluate::ScoredScene> scenes;
    for (std::size_t i = 0; i < args->truth.size(); ++i) {
      evaluate::ScoredScene s{args->truth[i], args->labels[i], {}};
      s.score = evaluate::scoreSegmentation(io::loadLabels(args->truth[i]), io::loadLabels(args->labels[i]),
                                            args->truth[i], args->labels[i]);
      scenes.push_back(std::move(s));
    }
    const nlohmann::json j = evaluate::segmentationMetricsJson(scenes, groups);
    writeOutput(args->output, io::jsonText(j));
    const auto& o = j["overall"];
    spdlog::info("{} scene(s): {} objects, {} segments, F1 {}", scenes.size(), o["objects"].get<std::size_t>(),
                 o["segments"].get<std::size_t>(), o["f1"].dump());
    if (j.contains("groups")) logGroups(o, j["groups"]);
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
