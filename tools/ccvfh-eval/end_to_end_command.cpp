// ccvfh-eval end-to-end: every segment of the scenes, classified as a user would without labels,
// scored against the labelled objects (lib/evaluate/end_to_end.hpp; docs/scenes.md).
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/end_to_end.hpp"
#include "grasp/predictions.hpp"
#include "io/atomic_file.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/scene_box_labels.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {

EvalCommand addEndToEndCommand(CLI::App& parent) {
  struct Args {
    std::vector<std::string> segments, predictions;
    std::string boxes, scenes, output;
    double min_iou = 0.5;
    std::vector<double> thresholds;
  };
  auto a = std::make_shared<Args>();
  EvalCommand c;
  c.app = parent.add_subcommand("end-to-end", "Score every segment's predicted class against the labelled objects "
                                              "(unknown = no claim; unmatched segments given a class are errors)");
  c.app->add_option("SEGMENTS_DIR", a->segments, "ccvfh-segment folders, one per scene or frame")->required();
  c.app->add_option("--predictions", a->predictions, "predictions.csv files (ccvfh-eval classify) of their segments")
      ->required();
  auto* boxes = c.app->add_option("--boxes", a->boxes, "labelled boxes: the video's .mat (frame number from the name)");
  auto* scenes = c.app->add_option("--scenes", a->scenes, "label PCDs: folder of <scene>_labels.pcd and <scene>.json");
  boxes->excludes(scenes);
  c.app->add_option("--min-iou", a->min_iou, "pixel-box IoU a match needs (--boxes)")->capture_default_str();
  c.app->add_option("--thresholds", a->thresholds,
                    "Also score each threshold T: a segment is its svm_class where its score reaches T, unknown "
                    "below (metrics.json \"curve\": what ccvfh-eval classify --reject-below T would give)")
      ->delimiter(',');
  c.app->add_option("--output", a->output, "Folder for predictions.csv (id,predicted,score), metrics.json and table.md")->required();
  c.run = [a] {
    if (a->boxes.empty() == a->scenes.empty())
      throw io::InputError("ccvfh-eval end-to-end needs --boxes MAT or --scenes DIR: the labelled objects to score against");
    evaluate::EndToEndTruth truth;
    if (!a->boxes.empty()) {
      const auto labels = io::readSceneBoxLabels(a->boxes);
      std::vector<evaluate::FrameBoxMatch> frames;
      for (const auto& dir : a->segments) frames.push_back(evaluate::matchSegmentsToBoxes(dir, labels, 0, a->min_iou));
      truth = evaluate::endToEndTruth(frames);
    } else {
      truth = evaluate::endToEndTruth(std::vector<std::filesystem::path>(a->segments.begin(), a->segments.end()), a->scenes);
    }
    std::map<std::string, evaluate::SegmentPrediction> predictions;
    std::map<std::string, std::string> predicted, svm_class;
    for (const auto& file : a->predictions)
      for (const auto& p : grasp::readPredictions(file)) {
        if (!predictions.emplace(p.id, evaluate::SegmentPrediction{p.predicted, p.score}).second)
          throw io::InputError(file, "line " + std::to_string(p.line) + ": object " + p.id + " is also in an earlier file",
                               "give each segment's prediction once");
        predicted[p.id] = p.predicted;
        svm_class[p.id] = p.svm_class.empty() ? p.predicted : p.svm_class;
      }
    const auto m = evaluate::scoreEndToEnd(truth, predicted, a->predictions.front());
    if (m.unpredicted > 0)
      spdlog::warn("{} of {} segments have no prediction (not described?): counted as neither TP nor FP", m.unpredicted,
                   m.segments);
    nlohmann::json metrics = evaluate::toJson(m);
    for (const double t : a->thresholds) {
      if (!(t >= 0 && t <= 1)) throw io::InputError("--thresholds must be scores in [0, 1]");
      // The classifier's class where the score reaches T (a background class stays unknown).
      std::map<std::string, std::string> at = svm_class;
      for (auto& [id, cls] : at)
        if (const auto& p = predictions.at(id); p.score && *p.score < t) cls = io::kUnknownLabel;
      const auto mt = evaluate::scoreEndToEnd(truth, at, a->predictions.front());
      metrics["curve"].push_back({{"threshold", t},
                                  {"precision", mt.overall.precision},
                                  {"recall", mt.overall.recall},
                                  {"f1", mt.overall.f1},
                                  {"unknown", mt.unknown}});
    }
    const std::filesystem::path out(a->output);
    io::ensureDirectory(out);
    // All three or none: a metrics.json never sits beside the predictions of another run.
    const std::string csv = evaluate::endToEndPredictionsCsv(truth, predictions), json = io::jsonText(metrics),
                      table = evaluate::endToEndTable(m);
    io::writeFilesAtomic({{out / "predictions.csv", csv}, {out / "metrics.json", json}, {out / "table.md", table}});
    spdlog::info("{} segments ({} unknown): precision {:.3f}, recall {:.3f}, F1 {:.3f} over {} labelled objects; "
                 "wrote {} in {:.2f} s",
                 m.segments, m.unknown, m.overall.precision, m.overall.recall, m.overall.f1, m.overall.labelled,
                 a->output, elapsedSeconds());
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
