// ccvfh-eval detection: how many labelled boxes of a video's frames the segmentation found
// (Washington RGB-D Scenes; docs/scenes.md).
#include <memory>

#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/box_truth.hpp"
#include "io/json_file.hpp"
#include "io/scene_box_labels.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {

EvalCommand addDetectionCommand(CLI::App& parent) {
  struct Args { std::string boxes, output; std::vector<std::string> segments; double min_iou = 0.5; };
  auto a = std::make_shared<Args>();
  EvalCommand c;
  c.app = parent.add_subcommand("detection", "Score segmentations against labelled boxes: found boxes per category");
  c.app->add_option("SEGMENTS_DIR", a->segments, "ccvfh-segment folders, one per frame (frame number from the scene's name)")
      ->required();
  c.app->add_option("--boxes", a->boxes, "the video's label file (<place>_<video>.mat)")->required();
  c.app->add_option("--min-iou", a->min_iou, "pixel-box IoU a match needs")->capture_default_str();
  c.app->add_option("--output", a->output, "detection.json")->required();
  c.run = [a] {
    const auto labels = io::readSceneBoxLabels(a->boxes);
    std::vector<evaluate::FrameBoxMatch> frames;
    for (const auto& dir : a->segments) frames.push_back(evaluate::matchSegmentsToBoxes(dir, labels, 0, a->min_iou));
    const nlohmann::json j = evaluate::detectionSummary(frames, a->min_iou);
    io::writeJsonFile(a->output, j);
    spdlog::info("{} frames: {} of {} labelled boxes found (recall {:.3f}), {} unmatched segments; wrote {} in {:.2f} s",
                 frames.size(), j["overall"]["found"].get<std::size_t>(), j["overall"]["labelled"].get<std::size_t>(),
                 j["overall"]["recall"].get<double>(), j["overall"]["unmatched_segments"].get<std::size_t>(), a->output,
                 elapsedSeconds());
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
