#pragma once
// A features table made by N independent processes (`ccvfh-describe --shard I/N`, one cluster
// job each) and merged back into exactly the file one process would have written. Every part's
// sidecar carries a "shard" record; the merge refuses anything that does not tile one run.
// Rules: docs/scale-out.md.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "describe/batch.hpp"
#include "io/feature_table.hpp"
#include "io/shard.hpp"

namespace ccvfh::describe {

struct ShardSlice {
  std::vector<DescribeItem> items;  // the shard's contiguous slice, in list order
  nlohmann::json record;            // goes into the part's sidecar under "shard"
};

// The slice of `items` that `shard` takes. The record names the shard, the slice, every id in it,
// and fingerprints the whole list and `load` (the camera of RGB-D inputs): parts of another run
// do not merge. Throws InputError when an id occurs twice in `items` (a merge could not tell the
// two apart).
ShardSlice takeShard(const std::vector<DescribeItem>& items, const io::Shard& shard, const io::LoadOptions& load);

struct MergedTable {
  io::FeatureTable table;
  nlohmann::json extra_sidecar;  // the parts' extras without "shard", "skipped" lists joined
};

// Reads the parts (in any order) and joins them in shard order. Throws InputError naming the
// offending part when one is missing, given twice, from another run (descriptor, parameters,
// input list, camera or shard count differ), or when an input appears in two parts or in none.
// Nothing is written: the caller writes the result only once all of it has been checked.
MergedTable mergeShards(const std::vector<std::filesystem::path>& parts);

}  // namespace ccvfh::describe
