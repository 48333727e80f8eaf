#include "segment/standing_parts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "segment/footprint_polygon.hpp"
#include "segment/part_colour.hpp"
#include "segment/part_union.hpp"

namespace ccvfh::segment {
namespace {

// An overhang (below): pixels along which the upper part is nearer, and how much of the lower part
// its outline must cover seen from above; 5-20 pixels and 0.5-0.9 give the same figures.
constexpr int kMinOverhang = 10;
constexpr float kOverhangCover = 0.6f;

// The share of the part's pixels at most `cut` high that face up (within the cosine `up_cos`).
float upShareBelow(const NormalImage& ni, const std::vector<int>& part, const std::vector<float>& height,
                   const Eigen::Vector3f& up, float up_cos, float cut) {
  std::size_t low = 0, facing_up = 0;
  for (std::size_t k = 0; k < part.size(); ++k) {
    if (height[k] > cut) continue;
    ++low;
    facing_up += ni.valid(part[k]) && ni.at(part[k]).dot(up) > up_cos;
  }
  return low ? static_cast<float>(facing_up) / static_cast<float>(low) : 0.0f;
}

// The share of `lower`'s points that lie, seen from above (in the plane of `up`), inside the
// convex outline of `upper`'s.
float coveredFromAbove(const io::Cloud& cloud, const Eigen::Vector3f& up, const std::vector<int>& upper,
                       const std::vector<int>& lower) {
  const Eigen::Vector3f e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  auto flat = [&](const std::vector<int>& part) {
    std::vector<Eigen::Vector2f> q;
    q.reserve(part.size());
    for (int i : part) q.emplace_back(e1.dot(cloud[i].getVector3fMap()), e2.dot(cloud[i].getVector3fMap()));
    return q;
  };
  const auto points = flat(lower);
  return static_cast<float>(countCovered(points, convexHull(flat(upper)))) / static_cast<float>(points.size());
}

// What surrounds `part` in the image most: of the parts `owner` names, the one found beyond both
// ends of the most rows that cross `part`, and of the most columns, within `reach` pixels over
// pixels of any other part or of none (the up-facing crease between a container's floor and its
// wall leaves strips of pixels cut from both, up to two normal windows wide). Returns that part and
// the lesser of its shares of the rows and of the columns; (-1, 0) when none.
std::pair<int, float> surroundingPart(const std::vector<int>& owner, int w, int h, const std::vector<int>& part,
                                      int self, int reach) {
  int u0 = w, u1 = -1, v0 = h, v1 = -1;
  for (int i : part) {
    u0 = std::min(u0, i % w); u1 = std::max(u1, i % w);
    v0 = std::min(v0, i / w); v1 = std::max(v1, i / w);
  }
  // Per row (column) of the part's box, its first and last pixel there.
  std::vector<std::pair<int, int>> rows(v1 - v0 + 1, {w, -1}), cols(u1 - u0 + 1, {h, -1});
  for (int i : part) {
    const int u = i % w, v = i / w;
    auto& r = rows[v - v0];
    r = {std::min(r.first, u), std::max(r.second, u)};
    auto& c = cols[u - u0];
    c = {std::min(c.first, v), std::max(c.second, v)};
  }
  // The parts met beyond an end (at most one per pixel walked), into `m`.
  auto met = [&](int u, int v, int du, int dv, std::vector<int>& m) {
    m.clear();
    for (int d = 1; d <= reach; ++d) {
      const int x = u + d * du, y = v + d * dv;
      if (x < 0 || y < 0 || x >= w || y >= h) break;
      const int o = owner[y * w + x];
      if (o >= 0 && o != self && std::find(m.begin(), m.end(), o) == m.end()) m.push_back(o);
    }
  };
  // Parts met beyond both ends of a line, counted per part (few parts: a flat list).
  using Counts = std::vector<std::pair<int, int>>;
  std::vector<int> first, last;
  first.reserve(reach);
  last.reserve(reach);
  auto count = [&](Counts& n) {
    for (int o : first) {
      if (std::find(last.begin(), last.end(), o) == last.end()) continue;
      auto it = std::find_if(n.begin(), n.end(), [&](const auto& e) { return e.first == o; });
      if (it == n.end()) n.emplace_back(o, 1);
      else ++it->second;
    }
  };
  Counts by_rows, by_cols;
  int n_rows = 0, n_cols = 0;
  for (int k = 0; k < static_cast<int>(rows.size()); ++k) {
    if (rows[k].second < 0) continue;
    ++n_rows;
    met(rows[k].first, v0 + k, -1, 0, first);
    met(rows[k].second, v0 + k, 1, 0, last);
    count(by_rows);
  }
  for (int k = 0; k < static_cast<int>(cols.size()); ++k) {
    if (cols[k].second < 0) continue;
    ++n_cols;
    met(u0 + k, cols[k].first, 0, -1, first);
    met(u0 + k, cols[k].second, 0, 1, last);
    count(by_cols);
  }
  std::pair<int, float> best{-1, 0.0f};
  std::sort(by_rows.begin(), by_rows.end());  // ties: the first part
  for (const auto& row : by_rows) {
    const int o = row.first, r = row.second;  // not a structured binding: a lambda captures it
    const auto c = std::find_if(by_cols.begin(), by_cols.end(), [&](const auto& e) { return e.first == o; });
    if (c == by_cols.end()) continue;
    const float share = std::min(static_cast<float>(r) / static_cast<float>(n_rows),
                                 static_cast<float>(c->second) / static_cast<float>(n_cols));
    if (share > best.second) best = {o, share};
  }
  return best;
}

// (d) An open container's floor seen through its top: step 4 cuts it from the wall at their
// up-facing crease, and it is of any colour (lit from above, a glossy floor's highlight moves its
// chromaticity 0.07-0.19 from the wall's in the synthetic hollow scenes). After the rules above
// (a bowl's wall often comes in two parts, before and behind the floor, that they join), a
// standing object is part of the standing object that surrounds it most in the image
// (surroundingPart within `reach` pixels: on half or more of its rows and of its columns) when it
// ends lower (by the same-rim rule's 1 cm) and that object's outline seen from above covers it
// (the overhang rule's 60 %). Something in front of a wall or a blind lies under their outline
// too, but they do not surround it: the table shows below it.
void joinContainerFloors(const io::Cloud& cloud, const std::vector<std::vector<int>>& parts,
                         const std::vector<int>& owner, const std::vector<char>& standing,
                         const std::vector<float>& top, const Eigen::Vector3f& up, int reach, UnionFind& uf) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  // The objects so far, by root part: their parts, top and whether one of their parts stands.
  std::vector<std::vector<int>> members(parts.size());
  std::vector<float> g_top(parts.size(), -1e9f);
  std::vector<char> g_standing(parts.size(), 0);
  std::vector<int> g_owner = owner;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const int r = uf.find(static_cast<int>(k));
    members[r].push_back(static_cast<int>(k));
    g_top[r] = std::max(g_top[r], top[k]);
    g_standing[r] |= standing[k];
    if (r != static_cast<int>(k))
      for (int i : parts[k]) g_owner[i] = r;
  }
  // An object's pixels: its one part's, or its parts' gathered once.
  std::map<int, std::vector<int>> gathered;
  auto pixelsOf = [&](int r) -> const std::vector<int>& {
    if (members[r].size() == 1) return parts[members[r].front()];
    auto it = gathered.find(r);
    if (it != gathered.end()) return it->second;
    std::vector<int> p;
    for (int k : members[r]) p.insert(p.end(), parts[k].begin(), parts[k].end());
    return gathered.emplace(r, std::move(p)).first->second;
  };
  std::vector<std::pair<int, int>> joins;
  for (int r = 0; r < static_cast<int>(parts.size()); ++r) {
    if (members[r].empty() || !g_standing[r]) continue;
    const auto [outer, share] = surroundingPart(g_owner, w, h, pixelsOf(r), r, reach);
    if (outer < 0 || share < 0.5f || !g_standing[outer] || g_top[r] >= g_top[outer] - 0.01f) continue;
    if (coveredFromAbove(cloud, up, pixelsOf(outer), pixelsOf(r)) >= kOverhangCover) joins.emplace_back(r, outer);
  }
  for (const auto& [a, b] : joins) uf.unite(a, b);
}

}  // namespace

std::vector<std::vector<int>> rejoinStandingParts(const io::Cloud& cloud, std::vector<std::vector<int>> parts,
                                                  const std::vector<std::pair<int, int>>& colour_edges,
                                                  const std::vector<std::pair<int, int>>& shape_edges,
                                                  const Eigen::Vector4f& support, float standing_height,
                                                  const NormalImage* normals, int normal_window) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  std::vector<int> owner(cloud.size(), -1);
  std::vector<char> standing(parts.size(), 0);
  std::vector<float> top(parts.size(), 0), bottom(parts.size(), 0);
  std::vector<Eigen::Vector2f> chroma(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) chroma[k] = meanChromaticity(cloud, parts[k]);
  const Eigen::Vector3f n = support.head<3>();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::vector<float> height;
    height.reserve(parts[k].size());
    for (int i : parts[k]) {
      owner[i] = static_cast<int>(k);
      height.push_back(n.dot(cloud[i].getVector3fMap()) + support[3]);
    }
    // The lowest percentile, not the minimum: a few pixels of the carrier can bleed in at a crease end.
    const std::size_t q = height.size() / 100;
    std::nth_element(height.begin(), height.begin() + q, height.end());
    standing[k] = height[q] < standing_height;
    bottom[k] = height[q];
    std::nth_element(height.begin(), height.end() - 1 - q, height.end());
    top[k] = height[height.size() - 1 - q];
  }
  // The pairs of parts step 4 set apart at a colour edge judged as a whole, and by shape alone
  // (region_growing.hpp).
  auto partPairs = [&](const std::vector<std::pair<int, int>>& links) {
    std::set<std::pair<int, int>> pairs;
    for (const auto& [a, b] : links) {
      const int pa = owner[a], pb = owner[b];
      if (pa >= 0 && pb >= 0 && pa != pb) pairs.emplace(std::min(pa, pb), std::max(pa, pb));
    }
    return pairs;
  };
  const std::set<std::pair<int, int>> colour_edge = partPairs(colour_edges), shape_edge = partPairs(shape_edges);
  std::map<std::pair<int, int>, int> touching;
  // Pixel pairs one above the other in the image: (upper part, lower part) when the upper pixel is
  // nearer by more than the links' reach (2 cm), and any other vertical contact, by unordered pair.
  std::map<std::pair<int, int>, int> overhangs, other_vertical;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int a = owner[v * w + u];
      if (a < 0) continue;
      // Neighbours up to 3 pixels away: the sensor loses a pixel or two at every depth edge.
      for (int d = 1; d <= 3; ++d) {
        const int right = u + d < w ? owner[v * w + u + d] : -1;
        if (right == a) break;
        if (right >= 0) { ++touching[{std::min(a, right), std::max(a, right)}]; break; }
      }
      for (int d = 1; d <= 3; ++d) {
        const int down = v + d < h ? owner[(v + d) * w + u] : -1;
        if (down == a) break;
        if (down < 0) continue;
        ++touching[{std::min(a, down), std::max(a, down)}];
        if (cloud[(v + d) * w + u].z - cloud[v * w + u].z > 0.02f) ++overhangs[{a, down}];
        else ++other_vertical[{std::min(a, down), std::max(a, down)}];
        break;
      }
    }
  UnionFind uf(parts.size());
  const float up_cos = std::cos(15.0f * static_cast<float>(M_PI) / 180.0f);
  // Once per part, not once per pair it touches: summed per pair, it was a third of this step's
  // perf samples on a Washington frame.
  std::vector<float> mean_depth(parts.size());
  std::vector<char> depth_known(parts.size(), 0);
  auto meanDepth = [&](int k) {
    if (!depth_known[k]) {
      double z = 0;
      for (int i : parts[k]) z += cloud[i].z;
      mean_depth[k] = static_cast<float>(z / static_cast<double>(parts[k].size()));
      depth_known[k] = 1;
    }
    return mean_depth[k];
  };
  auto supports = [&](int carrier, float at) {  // up-facing pixels of `carrier` just under height `at`
    std::size_t n_up = 0;
    for (int i : parts[carrier]) {
      if (!normals->valid(i) || normals->at(i).dot(n) < up_cos) continue;
      const float hgt = n.dot(cloud[i].getVector3fMap()) + support[3];
      n_up += hgt > at - 0.02f && hgt < at + 0.01f;
    }
    return n_up >= 50;
  };
  // Whether `hanging` is held up by nothing of `other`: seen level with or in front of it (a part
  // seen behind another may just have its bottom hidden by it) with no up-facing surface of it just
  // under its lowest points.
  auto hangsFrom = [&](int hanging, int other) {
    return meanDepth(hanging) <= meanDepth(other) + 0.03f && !supports(other, bottom[hanging]);
  };
  // (b)'s candidates, (hanging part, standing part, pixels where they touch).
  std::vector<std::tuple<int, int, int>> hangs_from;
  for (const auto& [pair, count] : touching) {
    if (count < 5) continue;
    // (c): two parts that only step 4's shape cut set apart, neither standing (slats of one blind,
    // a lid's band and its top), are one unless one is held up by the other.
    if (normals && shape_edge.count(pair) && !standing[pair.first] && !standing[pair.second]) {
      if (hangsFrom(pair.first, pair.second) || hangsFrom(pair.second, pair.first)) uf.unite(pair.first, pair.second);
      continue;
    }
    // Every rule below joins parts of one object; parts of two materials are two objects. But
    // for (b): parts that only the colour edge between them set apart are two objects only if the
    // one that does not stand is held up by something else (a cap of another colour on a bottle).
    const bool hangs = normals && standing[pair.first] != standing[pair.second];
    if ((chroma[pair.first] - chroma[pair.second]).norm() >= kOneMaterialChroma && !(hangs && colour_edge.count(pair)))
      continue;
    if (hangs) {
      const int hanging = standing[pair.first] ? pair.second : pair.first;
      const int other = hanging == pair.first ? pair.second : pair.first;
      if (hangsFrom(hanging, other)) hangs_from.emplace_back(hanging, other, count);
      continue;
    }
    // The rules below join two parts standing on one level: both on the table, or both carried,
    // their lowest points within the standing height of each other (a bowl's inside and outside
    // on a box: mOSD test57).
    if (standing[pair.first] != standing[pair.second] ||
        (!standing[pair.first] && std::abs(bottom[pair.first] - bottom[pair.second]) >= standing_height))
      continue;
    // A flared rim hides the wall just under it from a camera above: the rim (with the inside) and
    // the wall below meet in the image at a depth jump, the upper pixel nearer, and the rim's
    // outline covers the wall seen from above (0.95-1 of it over the bowl of Washington table_1's
    // frames 38-62). Two objects seen one over the other, a box leaning over another, are not
    // under one another's outline (0-0.26 on mOSD and Washington). docs/segment.md, step 5.
    const auto other = other_vertical.find(pair);
    const int n_other = other == other_vertical.end() ? 0 : other->second;
    auto overhangs_onto = [&](int upper, int lower) {
      const auto over = overhangs.find({upper, lower});
      const int n_over = over == overhangs.end() ? 0 : over->second;
      return n_over >= kMinOverhang && n_over >= 2 * n_other &&
             coveredFromAbove(cloud, n, parts[upper], parts[lower]) >= kOverhangCover;
    };
    if (overhangs_onto(pair.first, pair.second) || overhangs_onto(pair.second, pair.first)) {
      uf.unite(pair.first, pair.second);
      continue;
    }
    // An open container's inside and outside end at the same rim (see the header for the caveat).
    if (std::abs(top[pair.first] - top[pair.second]) < 0.01f && count >= 20) uf.unite(pair.first, pair.second);
  }
  // (b): a hanging part is part of one object, the standing part it touches most (ties: the first
  // pair). Joined to every part it hangs from, a piece touching two objects (a box's corner cut off
  // in front of a blind) would join the two.
  std::map<int, std::pair<int, int>> held_by;  // hanging part -> (pixels touching, standing part)
  for (const auto& [hanging, other, count] : hangs_from) {
    const auto it = held_by.find(hanging);
    if (it == held_by.end() || count > it->second.first) held_by[hanging] = {count, other};
  }
  for (const auto& [hanging, held] : held_by) uf.unite(hanging, held.second);
  joinContainerFloors(cloud, parts, owner, standing, top, n, 2 * normal_window, uf);
  return joinParts(parts, uf);
}

std::vector<std::vector<int>> splitStacks(const io::Cloud& cloud, const NormalImage& ni,
                                          std::vector<std::vector<int>> parts, const Eigen::Vector4f& support,
                                          std::size_t min_size) {
  constexpr float kBin = 0.005f;            // height histogram bin
  // A carrier's top: above the removed table band (8 mm) and its noise, and at least a centimetre
  // above the part's own bottom, the thinnest flat carrier of the issue (a DVD case is 1.4 cm, a
  // book 1-4 cm); docs/segment.md, step 8, has the figures of other values.
  constexpr float kMinCarrierHeight = 0.015f;
  constexpr float kMinCarrierThickness = 0.01f;
  constexpr float kAbove = 0.02f;            // the carried object must rise this far above h
  // A flat carrier this thin (a book, a DVD case) shows mostly its top: at least kThinUpShare of
  // the pixels up to its top face up (0.267-0.632 over the mOSD splits of carriers under 4.5 cm).
  // A lower piece that is mostly steep wall is the lower band of one object's wall, cut at the
  // height of a ledge it carries: a cap's crown above its brim (0.092-0.220 over the 66 cap
  // splits of Washington table_1's frames 1-62). docs/segment.md, step 8.
  constexpr float kThinCarrier = 0.045f;
  constexpr float kThinUpShare = 0.24f;
  const float up_cos = std::cos(15.0f * static_cast<float>(M_PI) / 180.0f);
  const Eigen::Vector3f n = support.head<3>();
  std::vector<std::vector<int>> out;
  std::vector<std::vector<int>> todo = std::move(parts);
  while (!todo.empty()) {
    std::vector<int> part = std::move(todo.back());
    todo.pop_back();
    std::vector<float> height(part.size());
    for (std::size_t k = 0; k < part.size(); ++k) height[k] = n.dot(cloud[part[k]].getVector3fMap()) + support[3];
    const float top = *std::max_element(height.begin(), height.end());
    std::vector<int> hist(static_cast<std::size_t>(top / kBin) + 2, 0);
    for (std::size_t k = 0; k < part.size(); ++k) {
      const int i = part[k];
      if (ni.valid(i) && ni.at(i).dot(n) > up_cos && height[k] > 0) ++hist[static_cast<std::size_t>(height[k] / kBin)];
    }
    // The part's own bottom: a carrier has some thickness above it (a piece cut from the top of
    // a lower box is not a new carrier, the inside bottom of a bowl is not the top of its foot).
    std::vector<float> sorted = height;
    const std::size_t q = sorted.size() / 100;
    std::nth_element(sorted.begin(), sorted.begin() + q, sorted.end());
    const float base = sorted[q];
    float split = -1;
    for (std::size_t b = 0; b + 1 < hist.size(); ++b) {
      const float h = (b + 1) * kBin;  // upper edge of the bin
      if (h < std::max(kMinCarrierHeight, base + kMinCarrierThickness) || hist[b] + hist[b + 1] < static_cast<int>(min_size))
        continue;
      // The whole up-facing patch, with its noise: extend over the bins that still hold a fair
      // share of it.
      std::size_t e = b + 1;
      const int peak = std::max(hist[b], hist[b + 1]);
      while (e + 1 < hist.size() && hist[e + 1] * 5 >= peak) ++e;
      const float cut = (e + 1) * kBin;
      std::size_t above = 0, below = 0;
      for (float x : height) {
        if (x > cut + kAbove) ++above;
        else if (x <= cut) ++below;
      }
      if (above < min_size || below < min_size) continue;
      if (cut - base < kThinCarrier && upShareBelow(ni, part, height, n, up_cos, cut) < kThinUpShare) continue;
      split = cut;
      break;
    }
    if (split < 0) { out.push_back(std::move(part)); continue; }
    std::vector<int> lower, upper;
    for (std::size_t k = 0; k < part.size(); ++k) (height[k] <= split ? lower : upper).push_back(part[k]);
    out.push_back(std::move(lower));
    todo.push_back(std::move(upper));
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.front() < y.front(); });
  return out;
}

}  // namespace ccvfh::segment
