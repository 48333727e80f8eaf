#include <memory>

#include <spdlog/spdlog.h>

#include "dataset_commands.hpp"
#include "evaluate/segment_truth.hpp"
#include "io/feature_table.hpp"

namespace ccvfh::tools {

DatasetCommand addLabelSegmentsCommand(CLI::App& parent) {
  struct Args { std::string segments, truth, scene, output; };
  auto a = std::make_shared<Args>();
  DatasetCommand c;
  c.app = parent.add_subcommand("label-segments",
                                "Match a segmentation to the ground truth and give each segment its true class");
  c.app->add_option("SEGMENTS_DIR", a->segments, "ccvfh-segment output folder")->required();
  c.app->add_option("--truth", a->truth, "ground-truth label PCD of the scene")->required();
  c.app->add_option("--scene-json", a->scene, "ground-truth objects of the scene (ccvfh-synth scene_NNN.json)")->required();
  c.app->add_option("--output", a->output, "CSV: id,label,instance,truth_object,iou")->required();
  c.run = [a] {
    const auto rows = evaluate::matchSegmentsToTruth(a->segments, a->truth, a->scene);
    std::size_t matched = 0;
    for (const auto& r : rows) matched += r.label.empty() ? 0 : 1;
    evaluate::writeSegmentTruth(a->output, rows);
    spdlog::info("{}: {} of {} segments matched a truth object (IoU >= 0.5)", a->segments, matched, rows.size());
    return 0;
  };
  return c;
}

DatasetCommand addRelabelCommand(CLI::App& parent) {
  struct Args { std::string features, output, unmatched; std::vector<std::string> truth; };
  auto a = std::make_shared<Args>();
  DatasetCommand c;
  c.app = parent.add_subcommand("relabel", "Label features of segmented objects with their true classes");
  c.app->add_option("FEATURES", a->features, "features.csv of segmented objects (ccvfh-describe)")->required();
  c.app->add_option("--truth", a->truth, "label-segments CSVs")->required();
  c.app->add_option("--output", a->output, "labelled features.csv (rows of unmatched segments are dropped)")->required();
  c.app->add_option("--unmatched-label", a->unmatched,
                    "keep the rows of unmatched segments with this label instead (unknown: a background class)");
  c.run = [a] {
    io::FeatureTable table = io::readFeatureTable(a->features);
    std::vector<evaluate::SegmentTruth> truth;
    for (const auto& f : a->truth) {
      auto rows = evaluate::readSegmentTruth(f);
      truth.insert(truth.end(), rows.begin(), rows.end());
    }
    const std::size_t dropped = evaluate::relabelFeatures(table, truth, a->unmatched);
    if (dropped > 0) spdlog::warn("{}: {} rows without a matched truth object dropped", a->features, dropped);
    io::writeFeatureTable(a->output, table, {{"relabelled_from", a->features}});
    spdlog::info("{}: {} labelled rows", a->output, table.rows());
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
