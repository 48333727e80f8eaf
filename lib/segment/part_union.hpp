#pragma once
// Union-find over pixels or parts, and the joined parts in an order that does not depend on the
// order of the unions (the organised path's determinism rests on it).
#include <algorithm>
#include <numeric>
#include <vector>

namespace ccvfh::segment {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a); b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // smallest index is the root: deterministic
  }
};

// The parts that `uf` joined, each sorted, ordered by first index (the same order whatever the
// order of the unions).
inline std::vector<std::vector<int>> joinParts(const std::vector<std::vector<int>>& parts, UnionFind& uf) {
  std::vector<std::vector<int>> merged(parts.size());
  std::vector<std::vector<std::size_t>> starts(parts.size());  // where each joined part begins in merged
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const int root = uf.find(static_cast<int>(k));
    auto& dst = merged[root];
    starts[root].push_back(dst.size());
    dst.insert(dst.end(), parts[k].begin(), parts[k].end());
  }
  std::vector<std::vector<int>> out;
  for (std::size_t r = 0; r < merged.size(); ++r) {
    auto& m = merged[r];
    if (m.empty()) continue;
    // Most parts join nothing and arrive sorted: sorting them again is n log n for nothing.
    if (!std::is_sorted(m.begin(), m.end())) {
      std::vector<std::size_t> b = starts[r];
      b.push_back(m.size());
      bool runs_sorted = true;
      for (std::size_t i = 0; i + 1 < b.size() && runs_sorted; ++i)
        runs_sorted = std::is_sorted(m.begin() + b[i], m.begin() + b[i + 1]);
      if (!runs_sorted) {
        std::sort(m.begin(), m.end());
      } else {
        // Sorted parts (connectedParts makes them so) are merged pairwise, n log(parts): sorting
        // their concatenation was 4 % of segmenting a Washington frame (perf samples). The
        // result is the one sorted order of the indices either way.
        while (b.size() > 2) {
          std::vector<std::size_t> next;
          std::size_t i = 0;
          for (; i + 2 < b.size(); i += 2) {
            std::inplace_merge(m.begin() + b[i], m.begin() + b[i + 1], m.begin() + b[i + 2]);
            next.push_back(b[i]);
          }
          if (i + 1 < b.size()) next.push_back(b[i]);  // an odd run out waits for the next round
          next.push_back(m.size());
          b = std::move(next);
        }
      }
    }
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.front() < y.front(); });
  return out;
}

}  // namespace ccvfh::segment
