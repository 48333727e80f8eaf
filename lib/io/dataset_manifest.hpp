#pragma once
// Dataset manifests (data-manifests/*.json): which clouds make up an experiment, where the real
// archives come from, how they are selected and split. The rules checked here are the ones
// written down in data-manifests/schema/dataset-manifest.schema.json.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ccvfh::io {

struct ManifestArchive {
  std::string instance, category, archive;
  std::optional<std::uint64_t> bytes;   // unknown for releases nobody has measured here
  std::optional<std::string> sha256;
};

struct DatasetManifest {
  std::string name, kind, source, description;
  std::string archive_base_url;          // empty: nothing to fetch
  std::vector<int> videos;
  std::vector<std::string> categories;   // washington-objects: category names
  std::vector<ManifestArchive> archives; // washington-objects, real: one per instance
  std::size_t per_category = 0;          // selection: clouds per category (0 = all)
  std::string selection_rule;            // "evenly-spaced" or "all"
  std::size_t train_per_category = 0, test_per_category = 0;
  std::uint64_t split_seed = 0;
  nlohmann::json raw;                    // the whole document, for fields only some steps need
};

// Reads and validates. Throws InputError naming the file and the offending key.
DatasetManifest loadDatasetManifest(const std::filesystem::path& path);
DatasetManifest parseDatasetManifest(const nlohmann::json& j, const std::filesystem::path& path);

// The clouds of a Washington-layout folder (…/rgbd-dataset/<category>/<instance>/<instance>_<video>_<frame>.pcd,
// or the frames of the image releases: washington_images.hpp; or the folder rgbd-dataset itself), chosen as the manifest's selection says: per category,
// sorted by (instance number, video, frame), then `per_category` evenly spaced ones.
// Throws InputError when a category has fewer clouds than asked.
struct SelectedCloud {
  std::filesystem::path path;
  std::string category, instance;
  int video = 0, frame = 0;
};
std::vector<SelectedCloud> selectWashingtonClouds(const DatasetManifest& m, const std::filesystem::path& dataset_dir);

// Makes `dir`/rgbd-dataset/<category>/<instance>/<file> symbolic links to the selection (to
// absolute paths), through a staging folder renamed into place, so that a Washington-layout
// reader sees exactly the selected clouds with their category labels.
void linkSelection(const std::vector<SelectedCloud>& clouds, const std::filesystem::path& dir);

// Parses "<instance>_<video>_<frame>.pcd" where instance may contain underscores (food_box_3);
// also the image releases' "<...>_crop.png" and "<...>.png" of the same frame.
bool parseWashingtonFileName(const std::string& file_name, std::string& instance, int& video, int& frame);

}  // namespace ccvfh::io
