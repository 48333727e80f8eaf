#include "evaluate/segment_truth.hpp"

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

#include "evaluate/segmentation_metrics.hpp"
#include "io/atomic_file.hpp"
#include "io/cloud_io.hpp"
#include "io/csv.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::evaluate {
namespace fs = std::filesystem;

std::vector<SegmentTruth> matchSegmentsToTruth(const fs::path& segments_dir, const fs::path& truth,
                                               const fs::path& scene_json, std::vector<std::string>* visible_classes) {
  const fs::path segments_file = segments_dir / "segments.json";
  const nlohmann::json seg = io::readJsonFile(segments_file);
  if (!seg.contains("input") || !seg["input"].is_object())
    throw io::InputError(segments_file, "has no \"input\" object", "re-run ccvfh-segment");
  const auto scene_path = io::requireKey<std::string>(seg["input"], "path", segments_file);

  const nlohmann::json scene = io::readJsonFile(scene_json);
  if (!scene.contains("objects") || !scene["objects"].is_array())
    throw io::InputError(scene_json, "has no \"objects\" list", "pass the scene's ground-truth JSON (ccvfh-synth)");
  std::map<int, std::pair<std::string, std::string>> classes;  // k -> (class, instance)
  for (const auto& o : scene["objects"])
    classes[io::requireKey<int>(o, "k", scene_json)] = {io::requireKey<std::string>(o, "class", scene_json),
                                                        io::requireKey<std::string>(o, "instance", scene_json)};

  const auto score = scoreSegmentation(io::loadLabels(truth), io::loadLabels(segments_dir / "labels.pcd"),
                                       truth.string(), (segments_dir / "labels.pcd").string());
  const auto class_of = [&](std::uint32_t k) -> const std::pair<std::string, std::string>& {
    const auto it = classes.find(static_cast<int>(k));
    if (it == classes.end())
      throw io::InputError(scene_json, "has no object k = " + std::to_string(k) + " found in " + truth.string(),
                           "the JSON and the label PCD belong to different scenes");
    return it->second;
  };
  if (visible_classes)
    for (const auto& [k, iou] : score.object_best_iou) visible_classes->push_back(class_of(k).first);
  std::vector<SegmentTruth> out;
  for (const auto& m : score.matches) {
    SegmentTruth t;
    t.id = scene_path + "#" + std::to_string(m.segment);
    t.iou = m.iou;
    if (m.truth_object && m.iou >= 0.5) {
      const auto& [cls, instance] = class_of(*m.truth_object);
      t.truth_object = static_cast<int>(*m.truth_object);
      t.label = cls;
      t.instance = instance;
    }
    out.push_back(t);
  }
  return out;
}

void writeSegmentTruth(const fs::path& csv, const std::vector<SegmentTruth>& rows) {
  std::string s = "id,label,instance,truth_object,iou\n";
  char buf[32];
  for (const auto& r : rows) {
    const auto res = std::to_chars(buf, buf + sizeof buf, r.iou);
    s += io::csvField(r.id) + "," + io::csvField(r.label) + "," + io::csvField(r.instance) + "," +
         std::to_string(r.truth_object) + "," + std::string(buf, res.ptr) + "\n";
  }
  io::writeFileAtomic(csv, s);
}

std::vector<SegmentTruth> readSegmentTruth(const fs::path& csv) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw io::InputError(csv, "cannot be opened", "check the path");
  std::string line;
  std::vector<std::string> cells;
  if (!std::getline(in, line) || line.rfind("id,label,instance,truth_object,iou", 0) != 0)
    throw io::InputError(csv, "line 1: expected the header id,label,instance,truth_object,iou",
                         "make it with ccvfh-dataset label-segments");
  std::vector<SegmentTruth> out;
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (!io::splitCsvRecord(line, cells) || cells.size() != 5)
      throw io::InputError(csv, "line " + std::to_string(lineno) + ": expected 5 columns", "the file is damaged");
    SegmentTruth t;
    t.id = cells[0];
    t.label = cells[1];
    t.instance = cells[2];
    const auto a = std::from_chars(cells[3].data(), cells[3].data() + cells[3].size(), t.truth_object);
    const auto b = std::from_chars(cells[4].data(), cells[4].data() + cells[4].size(), t.iou);
    if (a.ec != std::errc() || b.ec != std::errc())
      throw io::InputError(csv, "line " + std::to_string(lineno) + ": truth_object or iou is not a number", "the file is damaged");
    out.push_back(t);
  }
  return out;
}

std::size_t relabelFeatures(io::FeatureTable& table, const std::vector<SegmentTruth>& truth,
                            const std::string& unmatched_label) {
  std::map<std::string, std::string> label_of;  // rows of other scenes are no rows of this truth
  for (const auto& t : truth)
    if (!t.label.empty() || !unmatched_label.empty()) label_of[t.id] = t.label.empty() ? unmatched_label : t.label;
  io::FeatureTable out;
  out.descriptor = table.descriptor;
  out.parameters = table.parameters;
  out.dimension = table.dimension;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const auto it = label_of.find(table.ids[r]);
    if (it == label_of.end()) continue;
    out.addRow(table.ids[r], it->second, std::vector<float>(table.row(r), table.row(r) + table.dimension));
  }
  const std::size_t dropped = table.rows() - out.rows();
  table = std::move(out);
  return dropped;
}

}  // namespace ccvfh::evaluate
