#include "evaluate/end_to_end.hpp"

#include <charconv>
#include <set>

#include "evaluate/classification_metrics.hpp"
#include "io/csv.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::evaluate {
namespace {

void finish(EndToEndScores& s) {
  s.undefined.clear();
  s.fn = s.labelled - s.tp;
  s.precision = ratioOrZero(s.tp, s.tp + s.fp, "precision", s.undefined);
  s.recall = ratioOrZero(s.tp, s.labelled, "recall", s.undefined);
  s.f1 = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  if (s.precision + s.recall == 0) s.undefined.push_back("f1");
}

nlohmann::json scoresJson(const EndToEndScores& s) {
  return {{"labelled", s.labelled}, {"tp", s.tp},   {"fp", s.fp}, {"fn", s.fn}, {"precision", s.precision},
          {"recall", s.recall},     {"f1", s.f1}, {"undefined", s.undefined}};
}

}  // namespace

EndToEndTruth endToEndTruth(const std::vector<FrameBoxMatch>& frames) {
  EndToEndTruth t;
  for (const auto& f : frames) {
    t.segments.insert(t.segments.end(), f.segments.begin(), f.segments.end());
    for (const auto& b : f.boxes) ++t.labelled[b.category];
  }
  return t;
}

EndToEndTruth endToEndTruth(const std::vector<std::filesystem::path>& segments_dirs,
                            const std::filesystem::path& scenes_dir) {
  EndToEndTruth t;
  for (const auto& dir : segments_dirs) {
    const auto segments_file = dir / "segments.json";
    const nlohmann::json seg = io::readJsonFile(segments_file);
    if (!seg.contains("input") || !seg["input"].is_object())
      throw io::InputError(segments_file, "has no \"input\" object", "re-run ccvfh-segment");
    const std::string stem = std::filesystem::path(io::requireKey<std::string>(seg["input"], "path", segments_file)).stem();
    std::vector<std::string> visible;
    const auto rows = matchSegmentsToTruth(dir, scenes_dir / (stem + "_labels.pcd"), scenes_dir / (stem + ".json"),
                                           &visible);
    t.segments.insert(t.segments.end(), rows.begin(), rows.end());
    for (const auto& c : visible)
      if (c != io::kUnknownLabel) ++t.labelled[c];
  }
  return t;
}

std::string endToEndTable(const EndToEndMetrics& m) {
  std::string t = "| class | precision | recall | F1 | TP | FP | FN |\n|---|---|---|---|---|---|---|\n";
  auto row = [&](const EndToEndScores& s, const std::string& name) {
    t += "| " + name + " | " + formatPercent(s.precision) + " | " + formatPercent(s.recall) + " | " + formatF1(s.f1) +
         " | " + std::to_string(s.tp) + " | " + std::to_string(s.fp) + " | " + std::to_string(s.fn) + " |\n";
  };
  for (const auto& s : m.per_class) row(s, displayClassName(s.name));
  row(m.overall, "**overall**");
  t += "\n" + std::to_string(m.segments) + " segments: " + std::to_string(m.unknown) + " called unknown (" +
       std::to_string(m.unknown_matched) + " of them labelled objects), " + std::to_string(m.background_fp) +
       " unlabelled given a class, " + std::to_string(m.confused_fp) + " labelled given another class";
  if (m.distractor_segments > 0)
    t += "; " + std::to_string(m.distractor_rejected) + " of " + std::to_string(m.distractor_segments) +
         " distractor segments called unknown";
  return t + ".\n";
}

std::string endToEndPredictionsCsv(const EndToEndTruth& truth, const std::map<std::string, SegmentPrediction>& p) {
  std::string s = "id,predicted,score\n";
  char buf[32];
  for (const auto& seg : truth.segments) {
    const auto it = p.find(seg.id);
    if (it == p.end()) continue;
    s += io::csvField(seg.id) + "," + io::csvField(it->second.predicted) + ",";
    if (it->second.score) {
      const auto r = std::to_chars(buf, buf + sizeof buf, *it->second.score);
      s.append(buf, r.ptr);
    }
    s += "\n";
  }
  return s;
}

EndToEndMetrics scoreEndToEnd(const EndToEndTruth& truth, const std::map<std::string, std::string>& predicted,
                              const std::string& predictions_name) {
  std::set<std::string> ids;
  for (const auto& s : truth.segments) ids.insert(s.id);
  for (const auto& [id, cls] : predicted)
    if (!ids.count(id))
      throw io::InputError(predictions_name, "predicts object " + id + ", which is no segment of the scored scenes",
                           "give the predictions and the segmentations of the same run");

  std::map<std::string, EndToEndScores> by_key;  // classKey -> scores
  auto scores = [&](const std::string& name) -> EndToEndScores& {
    auto [it, added] = by_key.try_emplace(classKey(name));
    if (added) it->second.name = name;
    return it->second;
  };
  for (const auto& [cls, n] : truth.labelled) scores(cls).labelled += n;

  EndToEndMetrics m;
  m.segments = truth.segments.size();
  for (const auto& s : truth.segments) {
    // A labelled distractor (ccvfh-synth --distractors) is an object of no class: as the blinds.
    const bool distractor = s.label == io::kUnknownLabel;
    const std::string& label = distractor ? std::string() : s.label;
    m.distractor_segments += distractor;
    const auto p = predicted.find(s.id);
    if (p == predicted.end()) {
      ++m.unpredicted;
      continue;
    }
    if (p->second == io::kUnknownLabel) {
      ++m.unknown;
      m.unknown_matched += !label.empty();
      m.distractor_rejected += distractor;
      continue;
    }
    EndToEndScores& c = scores(p->second);
    if (!label.empty() && classKey(label) == classKey(p->second)) {
      ++c.tp;
      continue;
    }
    ++c.fp;
    ++(label.empty() ? m.background_fp : m.confused_fp);
  }
  m.overall.name = "overall";
  for (auto& [key, s] : by_key) {
    if (s.tp > s.labelled)
      throw std::logic_error("scoreEndToEnd: more segments matched class " + s.name + " than it has objects");
    finish(s);
    m.overall.labelled += s.labelled;
    m.overall.tp += s.tp;
    m.overall.fp += s.fp;
    m.per_class.push_back(s);
  }
  finish(m.overall);
  return m;
}

nlohmann::json toJson(const EndToEndMetrics& m) {
  nlohmann::json j;
  j["format"] = "ccvfh-end-to-end/1";
  j["rule"] = "every segment counts: TP = a segment matched (IoU >= 0.5, one per object) to a labelled object of its "
              "predicted class; FP = any other segment given a class; FN = a labelled object without a TP; a segment "
              "called unknown is neither; overall = counts pooled over classes (micro)";
  j["overall"] = scoresJson(m.overall);
  j["per_class"] = nlohmann::json::object();
  for (const auto& s : m.per_class) j["per_class"][s.name] = scoresJson(s);
  j["segments"] = {{"total", m.segments},           {"unknown", m.unknown},
                   {"unknown_matched", m.unknown_matched}, {"unpredicted", m.unpredicted},
                   {"background_fp", m.background_fp}, {"confused_fp", m.confused_fp}};
  if (m.distractor_segments > 0)
    j["distractors"] = {{"segments", m.distractor_segments}, {"rejected", m.distractor_rejected}};
  return j;
}

}  // namespace ccvfh::evaluate
