#pragma once
// One of N contiguous slices of a batch's sorted input list (`--shard I/N`), so that a cluster
// runs the slices as independent jobs and a merge puts them back together byte for byte.
// Layout and merge rules: docs/scale-out.md.
#include <cstddef>
#include <string>
#include <utility>

namespace ccvfh::io {

struct Shard {
  std::size_t index = 0;  // 0-based, as Slurm's SLURM_ARRAY_TASK_ID
  std::size_t count = 1;
  bool whole() const { return count == 1; }
  void check() const;  // throws InputError naming --shard
};

// "I/N" with 0 <= I < N; throws InputError naming --shard and the text.
Shard parseShard(const std::string& text);

// Items [first, second) of `total` that shard `s` takes: floor(total*I/N) to floor(total*(I+1)/N),
// so slices differ in size by at most one and some are empty when N > total.
std::pair<std::size_t, std::size_t> shardRange(std::size_t total, const Shard& s);

}  // namespace ccvfh::io
