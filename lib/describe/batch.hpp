#pragma once
// Many clouds -> one features table: input discovery (files, folders, segments folders,
// Washington-layout datasets) and the threaded batch. Policies: docs/describe.md ("Inputs").
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "describe/descriptor.hpp"
#include "io/cloud_io.hpp"
#include "io/feature_table.hpp"
#include "io/progress.hpp"

namespace ccvfh::describe {

struct DescribeItem {
  std::filesystem::path file;  // the PCD (or Washington image frame) to read
  std::string id;              // features.csv id: the file path, or <input.path>#<id> for segments
  std::string label;           // category (Washington layout), --label, or empty
  int view = 0;                // > 0: a partial view of the file (partial_views.hpp), cut by its id
};

// Expands the command-line inputs, in the order given; within a folder, sorted by path.
//  - a .pcd file                       -> itself
//  - a folder with segments.json       -> its objects (ids <input.path>#<id>)
//  - a folder with .pcd files in it    -> those files
//  - a folder <root>/<category>/<instance>/*.pcd (Washington layout) -> labels = category
// Wherever a .pcd is taken, so is a Washington image frame (a crop's <frame>_crop.png, a full
// frame's <frame>.png with its mask), sorted where its <frame>.pcd would be; a folder holding one
// frame in two forms is an InputError.
// `label` (if not empty) labels every item that has no label of its own. Throws InputError for
// a missing path, a folder with nothing to describe, or a broken segments.json.
std::vector<DescribeItem> collectInputs(const std::vector<std::filesystem::path>& inputs, const std::string& label);

struct BatchOptions {
  std::size_t jobs = 1;  // worker threads; the output does not depend on it
  bool strict = false;   // an unusable cloud is an InputError instead of a skipped row
  io::LoadOptions load;  // camera for RGB-D image inputs
  void check() const;
};

struct SkippedItem {
  std::string id;
  std::string reason;
};

struct BatchResult {
  io::FeatureTable table;             // rows in item order, skipped ones left out
  std::vector<SkippedItem> skipped;   // in item order
};

// Describes every item. Unreadable files are always an InputError; unusable clouds (see
// UnusableCloud) are skipped unless `batch.strict`. Progress is reported through `progress`.
BatchResult describeAll(const std::vector<DescribeItem>& items, const DescribeOptions& opt,
                        const BatchOptions& batch, const io::ProgressCallback& progress = {});

// The same, and in the same pass the tables of `parts`, descriptors contained in opt.descriptor
// (descriptorPartOffset: cvfh and color-hist in color-cvfh), so that the normals and regions
// they share are computed once. Each part's table and skipped list are those describeAll with
// that descriptor alone would give: its bins are cut from the whole vector, and where the whole
// descriptor is unusable (no colour, say) the part is described on its own. Results: the whole
// descriptor's first, then the parts in order. Throws InputError for a name that is no part.
std::vector<BatchResult> describeAllWithParts(const std::vector<DescribeItem>& items, const DescribeOptions& opt,
                                              const std::vector<std::string>& parts, const BatchOptions& batch,
                                              const io::ProgressCallback& progress = {});

}  // namespace ccvfh::describe
