#include "evaluate/segmentation_metrics.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "io/input_error.hpp"

namespace ccvfh::evaluate {
namespace {

constexpr double kMatchIou = 0.5;

nlohmann::json ratio(std::size_t num, std::size_t den) {
  return den ? nlohmann::json(static_cast<double>(num) / static_cast<double>(den)) : nlohmann::json(nullptr);
}

nlohmann::json summary(std::size_t objects, std::size_t segments, std::size_t found, std::size_t correct,
                       double sum_best_iou) {
  nlohmann::json j = {{"objects", objects}, {"segments", segments}, {"objects_found", found},
                      {"correct_segments", correct}, {"recall", ratio(found, objects)},
                      {"precision", ratio(correct, segments)}};
  if (objects && segments && (found + correct) > 0) {
    const double r = static_cast<double>(found) / objects, p = static_cast<double>(correct) / segments;
    j["f1"] = 2 * p * r / (p + r);
  } else if (objects && segments) {
    j["f1"] = 0.0;
  } else {
    j["f1"] = nullptr;
  }
  j["mean_best_iou"] = objects ? nlohmann::json(sum_best_iou / static_cast<double>(objects)) : nlohmann::json(nullptr);
  return j;
}


// Counts of `members` pooled (micro average), plus the mean of their own F1s (macro).
nlohmann::json pooled(const std::vector<ScoredScene>& scenes, const std::vector<std::size_t>& members,
                      const nlohmann::json& per_scene) {
  std::size_t o = 0, sg = 0, f = 0, c = 0, with_f1 = 0;
  double iou = 0, sum_f1 = 0;
  for (std::size_t k : members) {
    const auto& s = scenes[k].score;
    o += s.objects; sg += s.segments; f += s.objects_found; c += s.correct_segments; iou += s.sum_best_iou;
    if (!per_scene[k]["f1"].is_null()) { sum_f1 += per_scene[k]["f1"].get<double>(); ++with_f1; }
  }
  nlohmann::json j = summary(o, sg, f, c, iou);
  j["scenes"] = members.size();
  j["mean_scene_f1"] = with_f1 ? nlohmann::json(sum_f1 / static_cast<double>(with_f1)) : nlohmann::json(nullptr);
  return j;
}
}  // namespace

SegmentationScore scoreSegmentation(const io::LabelImage& truth, const io::LabelImage& labels,
                                    const std::string& truth_name, const std::string& labels_name) {
  if (truth.labels.size() != labels.labels.size() || truth.width != labels.width)
    throw io::InputError(labels_name, "has " + std::to_string(labels.width) + "x" +
                                          std::to_string(labels.height) + " labels but " + truth_name +
                                          " has " + std::to_string(truth.width) + "x" +
                                          std::to_string(truth.height),
                         "pair each --labels with the --truth of the same scene");
  std::map<std::uint32_t, std::size_t> object_size, segment_size;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> overlap;  // (object, segment)
  for (std::size_t i = 0; i < truth.labels.size(); ++i) {
    const std::uint32_t t = truth.labels[i];
    if (t == 0) continue;  // invalid point
    const std::uint32_t obj = t >= 20 ? t / 10 : 0;
    const std::uint32_t seg = labels.labels[i];
    if (obj) ++object_size[obj];
    if (seg) ++segment_size[seg];
    if (obj && seg) ++overlap[{obj, seg}];
  }
  std::map<std::uint32_t, double> best_obj, best_seg;
  std::map<std::uint32_t, std::uint32_t> best_seg_obj;
  for (const auto& [key, both] : overlap) {
    const auto [obj, seg] = key;
    const double iou = static_cast<double>(both) /
                       static_cast<double>(object_size[obj] + segment_size[seg] - both);
    best_obj[obj] = std::max(best_obj[obj], iou);
    if (iou > best_seg[seg]) {
      best_seg[seg] = iou;
      best_seg_obj[seg] = obj;
    }
  }
  SegmentationScore s;
  s.objects = object_size.size();
  s.segments = segment_size.size();
  for (const auto& [obj, size] : object_size) {
    (void)size;
    const double b = best_obj.count(obj) ? best_obj[obj] : 0.0;
    s.object_best_iou.emplace_back(obj, b);
    s.sum_best_iou += b;
    s.objects_found += b >= kMatchIou;
  }
  for (const auto& [seg, size] : segment_size) {
    (void)size;
    SegmentMatch m;
    m.segment = seg;
    if (best_seg_obj.count(seg)) {
      m.truth_object = best_seg_obj[seg];
      m.iou = best_seg[seg];
    }
    s.correct_segments += m.iou >= kMatchIou;
    s.matches.push_back(m);
  }
  return s;
}

std::optional<int> sceneNumber(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  std::size_t b = stem.size();
  while (b > 0 && std::isdigit(static_cast<unsigned char>(stem[b - 1]))) --b;
  if (b == stem.size() || stem.size() - b > 9) return std::nullopt;
  return std::stoi(stem.substr(b));
}

std::vector<SceneGroup> sceneGroups(const std::string& preset_or_file) {
  // Scene numbers of each group as published with the data set (Richtsfeld et al. 2012, OSD;
  // mOSD keeps them).
  if (preset_or_file == "mosd-learn")
    return {{"boxes", {{0, 16}}}, {"stacked", {{17, 24}}}, {"occluded", {{25, 32}}}, {"cylinders", {{33, 44}}}};
  if (preset_or_file == "mosd-test")
    return {{"boxes", {{0, 15}}},    {"stacked", {{16, 23}}}, {"occluded", {{24, 30}}},
            {"cylinders", {{31, 42}}}, {"mixed", {{43, 54}}},  {"complex", {{55, 64}}}};
  std::ifstream in(preset_or_file);
  if (!in)
    throw io::InputError(preset_or_file, "cannot be read as a groups file",
                         "give mosd-learn, mosd-test or a file of lines 'NAME FIRST LAST'");
  std::vector<SceneGroup> groups;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    line = line.substr(0, line.find('#'));
    std::istringstream ls(line);
    std::string name, extra;
    int first = 0, last = 0;
    if (!(ls >> name)) continue;
    if (!(ls >> first >> last) || (ls >> extra) || first > last || first < 0)
      throw io::InputError(preset_or_file, "line " + std::to_string(line_no) + " is not 'NAME FIRST LAST'",
                           "one group range per line, scene numbers with FIRST <= LAST");
    auto it = std::find_if(groups.begin(), groups.end(), [&](const SceneGroup& g) { return g.name == name; });
    if (it == groups.end()) it = groups.insert(groups.end(), SceneGroup{name, {}});
    it->ranges.emplace_back(first, last);
  }
  if (groups.empty())
    throw io::InputError(preset_or_file, "holds no group", "give one line 'NAME FIRST LAST' per group range");
  return groups;
}

nlohmann::json segmentationMetricsJson(const std::vector<ScoredScene>& scenes, const std::vector<SceneGroup>& groups) {
  nlohmann::json j;
  j["rule"] =
      "valid points: truth label != 0; objects: truth labels >= 20 merged by label / 10; segments: "
      "non-zero labels; IoU over valid points; found/correct at best IoU >= 0.5; overall pools the counts";
  j["scenes"] = nlohmann::json::array();
  for (const auto& sc : scenes) {
    const auto& s = sc.score;
    nlohmann::json e = summary(s.objects, s.segments, s.objects_found, s.correct_segments, s.sum_best_iou);
    e["truth"] = sc.truth;
    e["labels"] = sc.labels;
    e["matches"] = nlohmann::json::array();
    for (const auto& m : s.matches)
      e["matches"].push_back({{"segment", m.segment},
                              {"truth_object", m.truth_object ? nlohmann::json(*m.truth_object) : nlohmann::json(nullptr)},
                              {"iou", m.iou}});
    e["truth_objects"] = nlohmann::json::array();
    for (const auto& [obj, b] : s.object_best_iou) e["truth_objects"].push_back({{"object", obj}, {"best_iou", b}});
    j["scenes"].push_back(std::move(e));
  }
  std::vector<std::size_t> every(scenes.size());
  std::iota(every.begin(), every.end(), 0);
  j["overall"] = pooled(scenes, every, j["scenes"]);
  if (groups.empty()) return j;
  j["groups"] = nlohmann::json::array();
  for (const auto& g : groups) {
    std::vector<std::size_t> members;
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const auto number = sceneNumber(scenes[k].truth);
      if (number && std::any_of(g.ranges.begin(), g.ranges.end(),
                                [&](const auto& r) { return *number >= r.first && *number <= r.second; }))
        members.push_back(k);
    }
    nlohmann::json e = pooled(scenes, members, j["scenes"]);
    e["name"] = g.name;
    e["ranges"] = g.ranges;
    j["groups"].push_back(std::move(e));
  }
  return j;
}

}  // namespace ccvfh::evaluate
