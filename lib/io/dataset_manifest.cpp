#include "io/dataset_manifest.hpp"

#include <algorithm>
#include <cstring>
#include <tuple>

#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/washington_frame_files.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

// Character-class checks instead of std::regex: cheaper, and g++ 12 warns spuriously inside
// <regex> under -fsanitize=address.
bool allOf(const std::string& s, const char* extra, bool upper) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || (upper && c >= 'A' && c <= 'Z') ||
                    std::strchr(extra, c) != nullptr;
    if (!ok || c == '\0') return false;
  }
  return true;
}
bool isName(const std::string& s) { return allOf(s, "_-", false) && s[0] != '_' && s[0] != '-'; }
bool isArchiveName(const std::string& s) { return allOf(s, "_.-", true) && s != "." && s != ".."; }
bool isSha256(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}
bool isDigits(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

[[noreturn]] void bad(const fs::path& file, const std::string& what) {
  throw InputError(file, what, "see data-manifests/schema/dataset-manifest.schema.json");
}

std::string requireString(const nlohmann::json& j, const char* key, const fs::path& file) {
  if (!j.contains(key) || !j[key].is_string()) bad(file, std::string("\"") + key + "\" must be a string");
  return j[key].get<std::string>();
}

std::uint64_t requireCount(const nlohmann::json& j, const char* key, const fs::path& file, std::uint64_t min) {
  if (!j.contains(key) || !j[key].is_number_integer() || j[key].get<std::int64_t>() < static_cast<std::int64_t>(min))
    bad(file, std::string("\"") + key + "\" must be an integer >= " + std::to_string(min));
  return j[key].get<std::uint64_t>();
}

}  // namespace

bool parseWashingtonFileName(const std::string& name, std::string& instance, int& video, int& frame) {
  // <instance>_<video>_<frame>.pcd, where <instance> is <category>_<n> and the category may hold '_';
  // the image releases name the same frame <...>_crop.png and <...>.png.
  const auto hasSuffix = [&](const std::string& ext) {
    return name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
  };
  std::size_t cut = 0;
  for (const char* ext : {".pcd", "_crop.png", ".png"})
    if (cut == 0 && hasSuffix(ext)) cut = std::char_traits<char>::length(ext);
  if (cut == 0) return false;
  const std::string stem = name.substr(0, name.size() - cut);
  const auto u2 = stem.rfind('_');
  if (u2 == std::string::npos || u2 == 0) return false;
  const auto u1 = stem.rfind('_', u2 - 1);
  if (u1 == std::string::npos || u1 == 0) return false;
  const auto u0 = stem.rfind('_', u1 - 1);
  if (u0 == std::string::npos || u0 == 0) return false;
  const std::string inst = stem.substr(0, u1), v = stem.substr(u1 + 1, u2 - u1 - 1), f = stem.substr(u2 + 1);
  if (!isDigits(v) || !isDigits(f) || !isDigits(inst.substr(u0 + 1)) || !allOf(inst, "_", false)) return false;
  instance = inst;
  video = std::stoi(v);
  frame = std::stoi(f);
  return true;
}

DatasetManifest parseDatasetManifest(const nlohmann::json& j, const fs::path& file) {
  if (!j.is_object()) bad(file, "must be a JSON object");
  DatasetManifest m;
  m.raw = j;
  if (requireCount(j, "manifest_version", file, 1) != 1) bad(file, "\"manifest_version\" must be 1");
  m.name = requireString(j, "name", file);
  if (!isName(m.name)) bad(file, "\"name\" must be lower-case letters, digits, _ or -");
  m.kind = requireString(j, "kind", file);
  if (m.kind != "washington-objects" && m.kind != "tabletop-scenes" && m.kind != "washington-scenes")
    bad(file, "\"kind\" must be washington-objects, washington-scenes or tabletop-scenes");
  m.source = requireString(j, "source", file);
  if (m.source != "real" && m.source != "synthetic") bad(file, "\"source\" must be real or synthetic");
  m.description = requireString(j, "description", file);
  if (j.contains("archive_base_url") && !j["archive_base_url"].is_null())
    m.archive_base_url = requireString(j, "archive_base_url", file);
  if (m.source == "synthetic" && (!j.contains("synth") || !j["synth"].is_object()))
    bad(file, "a synthetic manifest needs a \"synth\" object");

  if (m.kind == "washington-objects") {
    if (!j.contains("videos") || !j["videos"].is_array() || j["videos"].empty()) bad(file, "\"videos\" must be a list");
    for (const auto& v : j["videos"]) {
      if (!v.is_number_integer() || v.get<int>() < 1) bad(file, "\"videos\" entries must be integers >= 1");
      m.videos.push_back(v.get<int>());
    }
    if (!j.contains("categories") || !j["categories"].is_array() || j["categories"].empty())
      bad(file, "\"categories\" must be a non-empty list");
    for (const auto& c : j["categories"]) {
      const std::string name = requireString(c, "name", file);
      if (!isName(name)) bad(file, "category \"" + name + "\" is not a valid name");
      m.categories.push_back(name);
      if (!c.contains("instances") || c["instances"].is_null()) continue;
      if (!c["instances"].is_array()) bad(file, "\"instances\" of " + name + " must be a list");
      for (const auto& i : c["instances"]) {
        ManifestArchive a;
        a.category = name;
        a.instance = requireString(i, "name", file);
        a.archive = requireString(i, "archive", file);
        if (!isArchiveName(a.archive)) bad(file, "archive \"" + a.archive + "\" is not a plain file name");
        if (i.contains("bytes") && !i["bytes"].is_null()) a.bytes = requireCount(i, "bytes", file, 1);
        if (i.contains("sha256") && !i["sha256"].is_null()) {
          a.sha256 = requireString(i, "sha256", file);
          if (!isSha256(*a.sha256)) bad(file, "sha256 of " + a.instance + " must be 64 hex digits");
        }
        m.archives.push_back(a);
      }
    }
    if (!j.contains("selection") || !j["selection"].is_object()) bad(file, "\"selection\" is missing");
    m.selection_rule = requireString(j["selection"], "rule", file);
    if (m.selection_rule != "evenly-spaced" && m.selection_rule != "all")
      bad(file, "selection \"rule\" must be evenly-spaced or all");
    m.per_category = requireCount(j["selection"], "per_category", file, 1);
    if (!j.contains("split") || !j["split"].is_object()) bad(file, "\"split\" is missing");
    m.train_per_category = requireCount(j["split"], "train_per_category", file, 1);
    m.test_per_category = requireCount(j["split"], "test_per_category", file, 1);
    m.split_seed = requireCount(j["split"], "seed", file, 0);
    if (m.train_per_category + m.test_per_category > m.per_category)
      bad(file, "split asks for more clouds than the selection keeps");
  } else if (m.kind == "washington-scenes") {
    // One archive holds every video: rgbd-scenes/<place>/<place>_<n>/ frames and <place>_<n>.mat labels.
    if (!j.contains("archive") || !j["archive"].is_object()) bad(file, "\"archive\" must be an object");
    ManifestArchive a;
    a.instance = m.name;
    a.archive = requireString(j["archive"], "name", file);
    if (!isArchiveName(a.archive)) bad(file, "archive \"" + a.archive + "\" is not a plain file name");
    if (j["archive"].contains("bytes") && !j["archive"]["bytes"].is_null()) a.bytes = requireCount(j["archive"], "bytes", file, 1);
    if (j["archive"].contains("sha256") && !j["archive"]["sha256"].is_null()) {
      a.sha256 = requireString(j["archive"], "sha256", file);
      if (!isSha256(*a.sha256)) bad(file, "sha256 of " + a.archive + " must be 64 hex digits");
    }
    m.archives.push_back(a);
    if (!j.contains("scene_videos") || !j["scene_videos"].is_array() || j["scene_videos"].empty())
      bad(file, "\"scene_videos\" must be a non-empty list");
    for (const auto& v : j["scene_videos"]) {
      const std::string name = requireString(v, "name", file);
      if (!isName(name)) bad(file, "scene video \"" + name + "\" is not a valid name");
      requireString(v, "place", file);
      if (!v.contains("frames")) bad(file, "scene video \"" + name + "\" has no \"frames\" (a count, or null until known)");
      if (!v["frames"].is_null()) requireCount(v, "frames", file, 1);
    }
    if (!j.contains("categories") || !j["categories"].is_array() || j["categories"].empty())
      bad(file, "\"categories\" must be a non-empty list");
    for (const auto& c : j["categories"]) m.categories.push_back(requireString(c, "name", file));
  } else {
    if (!j.contains("classes") || !j["classes"].is_array() || j["classes"].empty()) bad(file, "\"classes\" must be a list");
    for (const auto& c : j["classes"]) {
      m.categories.push_back(requireString(c, "name", file));
      requireCount(c, "training_clouds", file, 1);
      if (!c.contains("members") || !c["members"].is_array() || c["members"].empty())
        bad(file, "\"members\" of class " + m.categories.back() + " must be a non-empty list");
    }
    requireCount(j, "scenes", file, 1);
  }
  return m;
}

DatasetManifest loadDatasetManifest(const fs::path& path) { return parseDatasetManifest(readJsonFile(path), path); }

std::vector<SelectedCloud> selectWashingtonClouds(const DatasetManifest& m, const fs::path& dataset_dir) {
  fs::path root = dataset_dir;
  std::error_code ec;
  if (fs::is_directory(root / "rgbd-dataset", ec)) root /= "rgbd-dataset";
  if (!fs::is_directory(root, ec)) throw InputError(dataset_dir, "is not a folder", "pass the folder holding rgbd-dataset/");
  std::vector<SelectedCloud> out;
  for (const auto& category : m.categories) {
    const fs::path cdir = root / category;
    if (!fs::is_directory(cdir, ec))
      throw InputError(cdir, "is missing", "fetch or generate the dataset first (see Makefile.datasets)");
    std::vector<SelectedCloud> all;
    for (const auto& e : fs::recursive_directory_iterator(cdir, ec)) {
      if (!e.is_regular_file() || !isWashingtonObjectFrame(e.path())) continue;
      SelectedCloud c;
      c.category = category;
      if (!parseWashingtonFileName(e.path().filename().string(), c.instance, c.video, c.frame)) continue;
      if (!m.videos.empty() && std::find(m.videos.begin(), m.videos.end(), c.video) == m.videos.end()) continue;
      c.path = e.path();
      all.push_back(c);
    }
    auto instanceNumber = [](const std::string& inst) {
      const auto us = inst.rfind('_');
      return us == std::string::npos ? 0 : std::atoi(inst.c_str() + us + 1);
    };
    std::sort(all.begin(), all.end(), [&](const SelectedCloud& a, const SelectedCloud& b) {
      return std::make_tuple(instanceNumber(a.instance), a.instance, a.video, a.frame, a.path) <
             std::make_tuple(instanceNumber(b.instance), b.instance, b.video, b.frame, b.path);
    });
    for (std::size_t i = 1; i < all.size(); ++i)
      if (all[i].instance == all[i - 1].instance && all[i].video == all[i - 1].video && all[i].frame == all[i - 1].frame)
        throw InputError(all[i].path, "is the same frame as " + all[i - 1].path.string() + " in another form",
                         "keep one release of the dataset (point clouds, crops or full frames) per folder");
    if (m.selection_rule == "all" || m.per_category == 0) {
      out.insert(out.end(), all.begin(), all.end());
      continue;
    }
    if (all.size() < m.per_category)
      throw InputError(cdir, "has " + std::to_string(all.size()) + " clouds, the manifest selects " +
                                 std::to_string(m.per_category), "fetch all instances of the category");
    // Evenly spaced by index: element floor(i * n / k) for i in 0..k-1 — exact integer arithmetic.
    const std::size_t n = all.size(), k = m.per_category;
    for (std::size_t i = 0; i < k; ++i) out.push_back(all[i * n / k]);
  }
  return out;
}

void linkSelection(const std::vector<SelectedCloud>& clouds, const fs::path& dir) {
  const fs::path staging = dir.string() + ".staging";
  std::error_code ec;
  fs::remove_all(staging, ec);
  for (const auto& c : clouds) {
    const fs::path folder = staging / "rgbd-dataset" / c.category / c.instance;
    fs::create_directories(folder, ec);
    if (ec) throw InputError(folder, "cannot be created: " + ec.message(), "choose a writable output folder");
    // An image frame is several files that its reader finds beside each other.
    for (const auto& file : washingtonFrameFileList(c.path)) {
      fs::create_symlink(fs::absolute(file), folder / file.filename(), ec);
      if (ec) throw InputError(folder / file.filename(), "cannot be linked: " + ec.message(), "");
    }
  }
  fs::remove_all(dir, ec);
  fs::rename(staging, dir, ec);
  if (ec) throw InputError(dir, "cannot be written: " + ec.message(), "choose a writable output folder");
}

}  // namespace ccvfh::io
