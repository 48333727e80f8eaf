#include "evaluate/box_truth.hpp"

#include <algorithm>
#include <cctype>
#include <tuple>

#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::evaluate {
namespace fs = std::filesystem;

double rectIou(const PixelRect& a, const PixelRect& b) {
  const PixelRect inter{std::max(a.left, b.left), std::max(a.top, b.top), std::min(a.right, b.right),
                        std::min(a.bottom, b.bottom)};
  const long long i = inter.area();
  const long long u = a.area() + b.area() - i;
  return u > 0 ? static_cast<double>(i) / static_cast<double>(u) : 0.0;
}

std::vector<BoxMatch> matchRectsGreedy(const std::vector<PixelRect>& segments, const std::vector<PixelRect>& boxes,
                                       double min_iou) {
  std::vector<BoxMatch> candidates;
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      const double iou = rectIou(segments[s], boxes[b]);
      if (iou >= min_iou) candidates.push_back({s, b, iou});
    }
  std::sort(candidates.begin(), candidates.end(), [](const BoxMatch& x, const BoxMatch& y) {
    return std::make_tuple(-x.iou, x.segment, x.box) < std::make_tuple(-y.iou, y.segment, y.box);
  });
  std::vector<bool> seg_used(segments.size()), box_used(boxes.size());
  std::vector<BoxMatch> out;
  for (const auto& c : candidates) {
    if (seg_used[c.segment] || box_used[c.box]) continue;
    seg_used[c.segment] = box_used[c.box] = true;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const BoxMatch& x, const BoxMatch& y) { return x.segment < y.segment; });
  return out;
}

int washingtonFrameNumber(const fs::path& image) {
  const std::string stem = image.stem().string();
  const std::size_t us = stem.rfind('_');
  const std::string digits = us == std::string::npos ? "" : stem.substr(us + 1);
  const bool ok = !digits.empty() && digits.size() < 7 &&
                  std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); });
  if (!ok || std::stoi(digits) < 1)
    throw io::InputError(image, "has no frame number (expected <place>_<video>_<frame>.png)",
                         "name the frames as the Washington RGB-D Scenes dataset does, or give --frame");
  return std::stoi(digits);
}

FrameBoxMatch matchSegmentsToBoxes(const fs::path& segments_dir, const io::SceneBoxLabels& labels, int frame,
                                   double min_iou) {
  const fs::path file = segments_dir / "segments.json";
  const nlohmann::json j = io::readJsonFile(file);
  if (!j.contains("input") || !j["input"].is_object())
    throw io::InputError(file, "has no \"input\" object", "re-run ccvfh-segment");
  FrameBoxMatch out;
  out.scene = io::requireKey<std::string>(j["input"], "path", file);
  out.frame = frame > 0 ? frame : washingtonFrameNumber(out.scene);
  if (out.frame > static_cast<int>(labels.frames.size()))
    throw io::InputError(file, "is frame " + std::to_string(out.frame) + " but the label file has " +
                                   std::to_string(labels.frames.size()) + " frames",
                         "pass the .mat file of this video");
  out.boxes = labels.frames[out.frame - 1];
  if (!j.contains("objects") || !j["objects"].is_array()) throw io::InputError(file, "has no \"objects\" array", "re-run ccvfh-segment");
  std::vector<PixelRect> seg_rects, box_rects;
  for (const auto& o : j["objects"]) {
    const auto id = io::requireKey<long long>(o, "id", file);
    if (!o.contains("pixel_box") || !o["pixel_box"].is_array() || o["pixel_box"].size() != 4)
      throw io::InputError(file, "object " + std::to_string(id) + " has no pixel_box",
                           "labelled boxes need an organised scene (an RGB-D pair or an organised PCD)");
    const auto& b = o["pixel_box"];
    const int x = b[0].get<int>(), y = b[1].get<int>(), w = b[2].get<int>(), h = b[3].get<int>();
    seg_rects.push_back({x, y, x + w - 1, y + h - 1});
    SegmentTruth t;
    t.id = out.scene + "#" + std::to_string(id);
    out.segments.push_back(t);
  }
  for (const auto& b : out.boxes) box_rects.push_back({b.left, b.top, b.right, b.bottom});
  out.box_found.assign(out.boxes.size(), false);
  out.box_best_iou.assign(out.boxes.size(), 0.0);
  for (std::size_t b = 0; b < box_rects.size(); ++b)
    for (const auto& r : seg_rects) out.box_best_iou[b] = std::max(out.box_best_iou[b], rectIou(r, box_rects[b]));
  for (const auto& m : matchRectsGreedy(seg_rects, box_rects, min_iou)) {
    SegmentTruth& t = out.segments[m.segment];
    const io::LabelledBox& b = out.boxes[m.box];
    t.label = b.category;
    t.instance = b.category + "_" + std::to_string(b.instance);
    t.truth_object = static_cast<int>(m.box) + 1;
    t.iou = m.iou;
    out.box_found[m.box] = true;
  }
  return out;
}

nlohmann::json detectionSummary(const std::vector<FrameBoxMatch>& frames, double min_iou) {
  struct Count { std::size_t labelled = 0, found = 0; };
  std::map<std::string, Count> per;
  Count all;
  std::size_t unmatched = 0, segments = 0;
  nlohmann::json per_frame = nlohmann::json::array();
  for (const auto& f : frames) {
    std::size_t f_found = 0, f_unmatched = 0;
    nlohmann::json boxes = nlohmann::json::array();
    for (std::size_t b = 0; b < f.boxes.size(); ++b) {
      const io::LabelledBox& lb = f.boxes[b];
      boxes.push_back({{"category", lb.category}, {"instance", lb.instance},
                       {"box", {lb.left, lb.top, lb.right, lb.bottom}}, {"found", f.box_found[b]},
                       {"best_iou", b < f.box_best_iou.size() ? f.box_best_iou[b] : 0.0}});
      Count& c = per[f.boxes[b].category];
      ++c.labelled;
      ++all.labelled;
      if (f.box_found[b]) { ++c.found; ++all.found; ++f_found; }
    }
    for (const auto& s : f.segments) f_unmatched += s.label.empty();
    unmatched += f_unmatched;
    segments += f.segments.size();
    per_frame.push_back({{"frame", f.frame}, {"scene", f.scene}, {"labelled", f.boxes.size()}, {"found", f_found},
                         {"segments", f.segments.size()}, {"unmatched_segments", f_unmatched},
                         {"boxes", boxes}});
  }
  const auto entry = [](const Count& c) {
    return nlohmann::json{{"labelled", c.labelled}, {"found", c.found},
                          {"recall", c.labelled ? static_cast<double>(c.found) / c.labelled : 0.0}};
  };
  nlohmann::json j;
  j["format"] = "ccvfh-detection/1";
  j["min_iou"] = min_iou;
  j["frames"] = frames.size();
  j["categories"] = nlohmann::json::object();
  for (const auto& [name, c] : per) j["categories"][name] = entry(c);
  j["overall"] = entry(all);
  j["overall"]["segments"] = segments;
  j["overall"]["unmatched_segments"] = unmatched;
  j["per_frame"] = per_frame;
  return j;
}

}  // namespace ccvfh::evaluate
