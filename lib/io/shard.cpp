#include "io/shard.hpp"

#include <charconv>

#include "io/input_error.hpp"

namespace ccvfh::io {
namespace {

// A whole non-negative decimal number, nothing before or after it.
bool readCount(const std::string& s, std::size_t& out) {
  if (s.empty() || s.size() > 9) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

void Shard::check() const {
  if (count < 1) throw InputError("--shard " + std::to_string(index) + "/0: the count N must be at least 1");
  if (index >= count)
    throw InputError("--shard " + std::to_string(index) + "/" + std::to_string(count) +
                     ": the index I must be below N (0-based, as SLURM_ARRAY_TASK_ID)");
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !readCount(text.substr(0, slash), s.index) ||
      !readCount(text.substr(slash + 1), s.count))
    throw InputError("--shard " + text + ": expected I/N, two whole numbers with 0 <= I < N (e.g. 0/4)");
  s.check();
  return s;
}

std::pair<std::size_t, std::size_t> shardRange(std::size_t total, const Shard& s) {
  s.check();
  // In 128 bits: total x index must not wrap for the largest lists.
  const auto at = [&](std::size_t i) {
    return static_cast<std::size_t>(static_cast<unsigned __int128>(total) * i / s.count);
  };
  return {at(s.index), at(s.index + 1)};
}

}  // namespace ccvfh::io
