#include "segment/occlusion_merge.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "io/finite_point.hpp"
#include "io/kinect_noise.hpp"
#include "segment/part_colour.hpp"
#include "segment/part_union.hpp"

namespace ccvfh::segment {

std::vector<std::vector<int>> mergeOccludedParts(const io::Cloud& cloud, const NormalImage& ni,
                                                 std::vector<std::vector<int>> parts,
                                                 const LinkOptions& opt) {
  (void)opt;
  const int w = ni.width, h = ni.height;
  // Each part's pixels by row (owner) and by column (owner_t): a column scan through the row-major
  // table touches a new cache line at every pixel, and that was most of this step.
  std::vector<int> owner(cloud.size(), -1), owner_t(cloud.size(), -1);
  for (std::size_t k = 0; k < parts.size(); ++k)
    for (int i : parts[k]) {
      owner[i] = static_cast<int>(k);
      owner_t[static_cast<std::size_t>(i % w) * h + i / w] = static_cast<int>(k);
    }
  const float max_sin = std::sin(20.0f * static_cast<float>(M_PI) / 180.0f);
  std::map<std::pair<int, int>, int> votes;

  // One scanline, a row or a column: `own[pos]` is the part of pixel start + pos * step.
  auto scan = [&](const int* own, int count, int start, int step) {
    auto pixel = [&](int pos) { return start + pos * step; };
    // Last pixel position (on the line) of each part seen so far on this line, most recent last.
    std::vector<std::pair<int, int>> open;  // (part, position)
    for (int pos = 0; pos < count; ++pos) {
      const int b = own[pos];
      if (b < 0) continue;
      const bool continues = pos > 0 && own[pos - 1] == b;
      if (continues) {  // the previous pixel moved b's entry to the back
        open.back().second = pos;
        continue;
      }
      const int i = pixel(pos);
      const auto& pb = cloud[i];
      for (auto it = open.rbegin(); it != open.rend(); ++it) {
        const int a = it->first;
        if (a == b) break;
        const auto& pa = cloud[pixel(it->second)];
        const float front = std::min(pa.z, pb.z) - std::max(0.01f, 3.0f * io::kinectAxialSigma(pa.z));
        bool occluded = true, any_front = false;
        for (int g = it->second + 1; g < pos && occluded; ++g) {
          const auto& pg = cloud[pixel(g)];
          if (!io::finitePoint(pg)) continue;
          if (pg.z < front) any_front = true;
          else occluded = false;
        }
        if (!occluded) break;  // something at the same depth or behind separates them
        if (!any_front) continue;
        const int ia = pixel(it->second);
        if (!ni.valid(ia) || !ni.valid(i)) continue;
        const Eigen::Vector3f chord = pb.getVector3fMap() - pa.getVector3fMap();
        const float len = chord.norm();
        const float slack = max_sin * len + 3.0f * io::kinectAxialSigma(pa.z);
        if (std::abs(ni.at(ia).dot(chord)) < slack && std::abs(ni.at(i).dot(chord)) < slack)
          ++votes[{std::min(a, b), std::max(a, b)}];
      }
      // Track this part's latest pixel.
      auto found = std::find_if(open.begin(), open.end(), [&](const auto& e) { return e.first == b; });
      if (found != open.end()) open.erase(found);
      open.emplace_back(b, pos);
    }
  };
  for (int v = 0; v < h; ++v) scan(&owner[static_cast<std::size_t>(v) * w], w, v * w, 1);
  for (int u = 0; u < w; ++u) scan(&owner_t[static_cast<std::size_t>(u) * h], h, u, w);

  constexpr int kMinVotes = 5;  // scanlines; one or two can be chance alignments
  // Two boxes side by side behind a nearer object look like one box cut by it: the chord test
  // cannot tell them apart when their faces are coplanar. Their colours can (kOneObjectChroma,
  // part_colour.hpp; docs/segment.md, step 7).
  // The two ends of one surface hidden in its middle lie on the same scanlines, and across the
  // nearer object the chord lies in both on a fair share of those: 0.164-0.653 of the rows and
  // columns that cross both parts over every merge on mOSD learn and dev. A box and the clutter
  // beside it, with a cap in front of the gap, are aligned by chance on a few of the many lines
  // they share: 0.017-0.118 over every merge this step had made on Washington table_1's frames
  // 1-62 (the cereal box joined to the robot arm's wires in frames 46-60). docs/segment.md, step 7.
  constexpr float kMinVoteShare = 0.14f;
  auto sharedLines = [&](const std::vector<int>& a, const std::vector<int>& b) {
    std::vector<char> rows(static_cast<std::size_t>(h), 0), cols(static_cast<std::size_t>(w), 0);
    for (int i : a) { rows[i / w] |= 1; cols[i % w] |= 1; }
    for (int i : b) { rows[i / w] |= 2; cols[i % w] |= 2; }
    return std::count(rows.begin(), rows.end(), 3) + std::count(cols.begin(), cols.end(), 3);
  };
  UnionFind uf(parts.size());
  for (const auto& [pair, count] : votes) {  // colours and lines only for the few pairs with enough votes
    if (count < kMinVotes) continue;
    const auto& a = parts[pair.first];
    const auto& b = parts[pair.second];
    if ((meanChromaticity(cloud, a) - meanChromaticity(cloud, b)).norm() >= kOneObjectChroma) continue;
    if (static_cast<float>(count) < kMinVoteShare * static_cast<float>(sharedLines(a, b))) continue;
    uf.unite(pair.first, pair.second);
  }
  return joinParts(parts, uf);
}

}  // namespace ccvfh::segment
