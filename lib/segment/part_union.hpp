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
  for (std::size_t k = 0; k < parts.size(); ++k) {
    auto& dst = merged[uf.find(static_cast<int>(k))];
    dst.insert(dst.end(), parts[k].begin(), parts[k].end());
  }
  std::vector<std::vector<int>> out;
  for (auto& m : merged)
    if (!m.empty()) {
      // Most parts join nothing and arrive sorted: sorting them again is n log n for nothing.
      if (!std::is_sorted(m.begin(), m.end())) std::sort(m.begin(), m.end());
      out.push_back(std::move(m));
    }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.front() < y.front(); });
  return out;
}

}  // namespace ccvfh::segment
