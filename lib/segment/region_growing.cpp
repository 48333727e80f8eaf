#include "segment/region_growing.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "io/finite_point.hpp"
#include "io/kinect_noise.hpp"
#include "segment/part_colour.hpp"
#include "segment/part_union.hpp"
#include "segment/pixel_mask.hpp"

namespace ccvfh::segment {

namespace {

// The pixels `uf` joined, as parts in first-pixel order, and each root pixel's part.
struct Pieces {
  std::vector<int> slot;  // by root pixel
  std::vector<std::vector<int>> parts;
};

Pieces piecesOf(const io::Cloud& cloud, const std::vector<char>& keep, UnionFind& uf) {
  Pieces p;
  p.slot.assign(cloud.size(), -1);
  const int n = static_cast<int>(cloud.size());
  for (int i = nextSet(keep.data(), 0, n); i < n; i = nextSet(keep.data(), i + 1, n)) {
    const int root = uf.find(i);
    if (p.slot[root] < 0) {
      p.slot[root] = static_cast<int>(p.parts.size());
      p.parts.emplace_back();
    }
    p.parts[p.slot[root]].push_back(i);
  }
  return p;
}

// Joins, in `back` (over p.parts), each piece smaller than `min_part` to the piece nearest its
// mean chromaticity across `links` (nearest pairs first, judged on the pieces as they are, so the
// order of the links does not matter). Whether any was joined.
bool joinSmallPieces(const io::Cloud& cloud, const Pieces& p, UnionFind& uf,
                     const std::vector<std::pair<int, int>>& links, std::size_t min_part, UnionFind& back) {
  std::vector<std::size_t> size(p.parts.size());
  for (std::size_t k = 0; k < p.parts.size(); ++k) size[k] = p.parts[k].size();
  // Only a link with a small piece on a side can join: pieces only grow as they join.
  std::vector<std::pair<int, int>> candidates;
  for (const auto& [a, b] : links) {
    const int pa = p.slot[uf.find(a)], pb = p.slot[uf.find(b)];
    if (pa != pb && std::min(size[pa], size[pb]) < min_part) candidates.emplace_back(std::min(pa, pb), std::max(pa, pb));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<Eigen::Vector2f> chroma(p.parts.size());
  std::vector<char> chroma_known(p.parts.size(), 0);
  auto chromaOf = [&](int k) {
    if (!chroma_known[k]) chroma[k] = meanChromaticity(cloud, p.parts[k]), chroma_known[k] = 1;
    return chroma[k];
  };
  std::vector<std::tuple<float, int, int>> pairs;  // (colour distance, part, part)
  pairs.reserve(candidates.size());
  for (const auto& [pa, pb] : candidates) pairs.emplace_back((chromaOf(pa) - chromaOf(pb)).norm(), pa, pb);
  std::sort(pairs.begin(), pairs.end());
  bool joined = false;
  for (const auto& [d, pa, pb] : pairs) {
    const int ra = back.find(pa), rb = back.find(pb);
    if (ra == rb || std::min(size[ra], size[rb]) >= min_part) continue;
    back.unite(ra, rb);
    size[back.find(ra)] = size[ra] + size[rb];
    joined = true;
  }
  return joined;
}

// Where two objects of two colours touch, the geometry marks part of the colour edge between them
// (a hole, no normal, an upright crease: links cut between two colours) and leaves the rest smooth
// (flush or convex contact); where a print changes colour on one surface, the whole edge is smooth.
// So a colour edge within a part is judged as a whole: the part's pixels of one colour are pieces
// (the smooth links between two colours, `smooth`, set apart), pieces smaller than `min_part`
// joined to the neighbour nearest their colour across them (print, noise); two pieces stay apart
// when at least half of the links between them were cut (`cuts`), and are one otherwise. Unites the
// smooth links of the edges judged one object's in `uf`; appends the others to `cuts` and to
// `edges` (when given).
void colourEdgesOfObjects(const io::Cloud& cloud, const std::vector<char>& keep,
                          const std::vector<std::pair<int, int>>& smooth, std::size_t min_part, UnionFind& uf,
                          std::vector<std::pair<int, int>>& cuts, std::vector<std::pair<int, int>>* edges) {
  const Pieces p = piecesOf(cloud, keep, uf);
  UnionFind pieces(p.parts.size());
  joinSmallPieces(cloud, p, uf, smooth, min_part, pieces);
  auto piece = [&](int pixel) { return pieces.find(p.slot[uf.find(pixel)]); };
  // Each link between two pieces as (piece, piece, smooth or not); a run of one pair is its edge.
  std::vector<std::tuple<int, int, bool>> edge_links;
  auto add = [&](const std::vector<std::pair<int, int>>& links, bool is_smooth) {
    for (const auto& [a, b] : links) {
      const int pa = piece(a), pb = piece(b);
      if (pa != pb) edge_links.emplace_back(std::min(pa, pb), std::max(pa, pb), is_smooth);
    }
  };
  add(smooth, true);
  add(cuts, false);
  std::sort(edge_links.begin(), edge_links.end());
  std::vector<std::pair<int, int>> one_object;
  for (std::size_t k = 0, e = 0; k < edge_links.size(); k = e) {
    const int pa = std::get<0>(edge_links[k]), pb = std::get<1>(edge_links[k]);
    std::size_t n_smooth = 0;
    for (e = k; e < edge_links.size() && std::get<0>(edge_links[e]) == pa && std::get<1>(edge_links[e]) == pb; ++e)
      n_smooth += std::get<2>(edge_links[e]) ? 1 : 0;
    const std::size_t n_cut = (e - k) - n_smooth;
    if (n_smooth > n_cut) one_object.emplace_back(pa, pb);
  }
  for (const auto& [pa, pb] : one_object) pieces.unite(pa, pb);
  // Judged before any is united: `piece` reads the pixels' roots as `p` found them.
  std::vector<char> within(smooth.size());
  for (std::size_t k = 0; k < smooth.size(); ++k) within[k] = piece(smooth[k].first) == piece(smooth[k].second);
  for (std::size_t k = 0; k < smooth.size(); ++k) {
    if (within[k]) {
      uf.unite(smooth[k].first, smooth[k].second);
      continue;
    }
    cuts.push_back(smooth[k]);
    if (edges) edges->push_back(smooth[k]);
  }
}

// A cut that only the shape makes (an upright concave crease, the colours either side one object's)
// is weaker evidence than two colours: a handle's root, the band under a lid's lip, the strip of
// blended normals along a crease are cut off by it too. So a piece that only such cuts set apart
// must be as large as kShapePieceObjects objects (`min_part` each), or it goes back across them to
// the piece nearest its colour, as a piece below an object's size does across any cut. Unites those
// links in `uf`; appends the shape cuts to `edges` (when given), for step 5.
void shapeCutsOfObjects(const io::Cloud& cloud, const std::vector<char>& keep,
                        const std::vector<std::pair<int, int>>& cuts, std::size_t min_part, UnionFind& uf,
                        std::vector<std::pair<int, int>>* edges) {
  constexpr std::size_t kShapePieceObjects = 3;
  const Pieces p = piecesOf(cloud, keep, uf);
  UnionFind back(p.parts.size());
  if (joinSmallPieces(cloud, p, uf, cuts, kShapePieceObjects * min_part, back)) {
    // Judged before any is united: the pixels' roots are as `p` found them.
    std::vector<std::pair<int, int>> rejoined;
    for (const auto& [a, b] : cuts)
      if (back.find(p.slot[uf.find(a)]) == back.find(p.slot[uf.find(b)])) rejoined.emplace_back(a, b);
    for (const auto& [a, b] : rejoined) uf.unite(a, b);
  }
  if (edges) edges->insert(edges->end(), cuts.begin(), cuts.end());
}

// Whether two pixels' chromaticities differ by `bound` or more. Below kMinBrightness (r + g + b) a
// pixel's chromaticity is noise (a few levels of sensor noise over r + g + b), as in the shade of a
// crease, and says nothing.
bool chromaticitiesApart(const pcl::PointXYZRGB& a, const pcl::PointXYZRGB& b, float bound) {
  constexpr int kMinBrightness = 90;
  const int sa = a.r + a.g + a.b, sb = b.r + b.g + b.b;
  if (sa < kMinBrightness || sb < kMinBrightness) return false;
  const float dr = static_cast<float>(a.r) / sa - static_cast<float>(b.r) / sb;
  const float dg = static_cast<float>(a.g) / sa - static_cast<float>(b.g) / sb;
  return dr * dr + dg * dg >= bound * bound;
}

// Convexity test of Stein et al., "Object Partitioning using Local Convexity" (CVPR 2014): with
// normals towards the viewer, (n_a - n_b) . (x_a - x_b) > 0 for a convex edge.
bool concaveEdge(const Eigen::Vector3f& na, const Eigen::Vector3f& nb, const Eigen::Vector3f& d) {
  return (na - nb).dot(d) < 0;
}

}  // namespace

bool pixelsOfTwoObjects(const pcl::PointXYZRGB& a, const pcl::PointXYZRGB& b) {
  // Step 7's bound on one object's colours (part_colour.hpp), here pixel to pixel: pixels either
  // side of a crease in one object differ as its faces and its print do, not only as one material
  // does.
  return chromaticitiesApart(a, b, kOneObjectChroma);
}

float linkTolerance(const LinkOptions& opt, float z) {
  // 6 sigma of the axial noise: two samples of one surface differ by up to ~2 x 3 sigma.
  return std::max(opt.cluster_tolerance, 6.0f * io::kinectAxialSigma(z));
}

std::vector<std::vector<int>> connectedParts(const io::Cloud& cloud, const std::vector<char>& keep,
                                             const NormalImage& ni, const LinkOptions& opt,
                                             std::vector<std::pair<int, int>>* creases,
                                             const NormalRows* rows,
                                             std::vector<std::pair<int, int>>* colour_edges,
                                             std::vector<std::pair<int, int>>* shape_edges) {
  // The frame's size from the cloud: `ni` may still be filled in (see `rows`).
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  const float kFacesUpCos = std::cos(15.0f * static_cast<float>(M_PI) / 180.0f);
  UnionFind uf(cloud.size());
  // Why a link is cut, if it is: a crease with a side facing up, two objects' colours, or the shape
  // alone (an upright crease the surface does not bend on beyond); or, kept for now, a link the
  // normals find smooth (or convex) between two objects' colours, which the boundary it lies on
  // decides (colourEdgesOfObjects).
  enum Cut { kNone, kUpCrease, kColourCut, kShapeCut, kSmoothColour };
  // A link the normals cannot judge (across a hole, or with no normal on a side: beside a hole, at
  // a depth edge) is cut between two objects' colours, as an upright crease is: objects heaped
  // against each other meet across a few pixels without depth as often as in a crease, and such
  // links joined most of the heaps' objects that step 4 joined (docs/results/segmentation.md).
  auto unjudged = [&](int i, int j) { return pixelsOfTwoObjects(cloud[i], cloud[j]) ? kColourCut : kNone; };
  // The pixel whose colour stands for a side of a link: `at`, where that side's surface is read (the
  // normals' offset), when it is above the support too (beyond an object's edge lies the table's
  // colour), else the link's own pixel `end` on that side.
  auto colourPixel = [&](int at, int end) { return keep[at] ? at : end; };
  // Whether the surface bends on concavely beyond either side of the crease whose normals are
  // compared at (ua, va) and (ub, vb): between there and `offset` pixels farther out, the normals
  // differ by the crease angle too, in a concave edge. So they do in the inside of a bowl or a mug,
  // at the root of a handle or under a lid's lip, one object curving on; two convex objects in
  // contact meet in a crease between surfaces that do not. Where there is no normal farther out (the
  // object's edge), it does not.
  auto concaveBeyond = [&](int ua, int va, int ub, int vb) {
    auto bends = [&](int u1, int v1, int u2, int v2) {
      if (!ni.valid(u2, v2)) return false;
      const Eigen::Vector3f& n1 = ni.at(u1, v1);
      const Eigen::Vector3f& n2 = ni.at(u2, v2);
      return n1.dot(n2) < opt.concave_cos &&
             concaveEdge(n1, n2, cloud[v1 * w + u1].getVector3fMap() - cloud[v2 * w + u2].getVector3fMap());
    };
    if (va == vb)  // a link along a row
      return bends(ua, va, std::max(0, ua - opt.offset), va) || bends(ub, vb, std::min(w - 1, ub + opt.offset), vb);
    return bends(ua, va, ua, std::max(0, va - opt.offset)) || bends(ub, vb, ub, std::min(h - 1, vb + opt.offset));
  };
  // The link from i to j, its normals compared at (ua, va) and (ub, vb).
  auto crease = [&](int i, int j, int ua, int va, int ub, int vb) {
    if (!ni.valid(ua, va) || !ni.valid(ub, vb)) return unjudged(i, j);
    const Eigen::Vector3f& na = ni.at(ua, va);
    const Eigen::Vector3f& nb = ni.at(ub, vb);
    const int a = va * w + ua, b = vb * w + ub;
    auto smooth = [&] {
      return pixelsOfTwoObjects(cloud[colourPixel(a, i)], cloud[colourPixel(b, j)]) ? kSmoothColour : kNone;
    };
    if (na.dot(nb) >= opt.concave_cos) return smooth();
    const bool up = std::max(na.dot(opt.support_normal), nb.dot(opt.support_normal)) >= kFacesUpCos;
    const Eigen::Vector3f d = cloud[a].getVector3fMap() - cloud[b].getVector3fMap();
    const bool concave = concaveEdge(na, nb, d) && d.norm() < 0.15f;
    // Where neither side faces up (two objects side by side in contact, or the faces of one object),
    // the crease is cut between two objects' colours, and, of any colours, where the surface does
    // not bend on concavely beyond it (LinkOptions::support_normal).
    if (!up && !pixelsOfTwoObjects(cloud[a], cloud[b])) return concave && !concaveBeyond(ua, va, ub, vb) ? kShapeCut : kNone;
    if (!concave) return up ? kNone : smooth();
    return up ? kUpCrease : kColourCut;
  };
  // `colour_cuts`: the cuts a piece too small to be an object goes back across (below), the shape
  // cuts among them (also in `shape_cuts`).
  std::vector<std::pair<int, int>> colour_cuts, smooth_colour, shape_cuts;
  auto link = [&](int i, int j, Cut cut) {
    if (cut == kNone) uf.unite(i, j);
    else if (cut == kSmoothColour) smooth_colour.emplace_back(i, j);
    else if (cut == kColourCut) colour_cuts.emplace_back(i, j);
    else if (cut == kShapeCut) {
      colour_cuts.emplace_back(i, j);
      shape_cuts.emplace_back(i, j);
    } else if (creases) creases->emplace_back(i, j);
  };
  constexpr int kBand = 32;
  for (int v = 0; v < h; ++v) {
    // The lowest row a crease test of row v reads (concaveBeyond reads `offset` farther). The links
    // are faster than the normals: waiting for each row put this thread to sleep and woke it once
    // per row, so it waits for a band.
    const int needed = std::min(h - 1, v + 1 + 2 * opt.offset);
    if (rows && rows->done() < needed) rows->waitFor(std::min(h - 1, needed + kBand));
    const char* row = keep.data() + static_cast<std::size_t>(v) * w;
    for (int u = nextSet(row, 0, w); u < w; u = nextSet(row, u + 1, w)) {
      const int i = v * w + u;
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      const float tol = linkTolerance(opt, p.z());
      if (u + 1 < w && keep[i + 1] && (cloud[i + 1].getVector3fMap() - p).norm() < tol) {
        link(i, i + 1, crease(i, i + 1, std::max(0, u - opt.offset), v, std::min(w - 1, u + 1 + opt.offset), v));
      }
      if (v + 1 < h && keep[i + w] && (cloud[i + w].getVector3fMap() - p).norm() < tol) {
        link(i, i + w, crease(i, i + w, u, std::max(0, v - opt.offset), u, std::min(h - 1, v + 1 + opt.offset)));
      }
      // Across a run of pixels without depth to the next point of the row (column), when that
      // point is near enough in 3D; no crease test, the normals beside a hole are not reliable,
      // but the colour test of a link the normals cannot judge, read `offset` pixels beyond either
      // end (colourPixel): the ends of a hole between two objects are where they meet, and the
      // colour image, a pixel or two off the depth image, and the shade of a silhouette blend the
      // ends' colours there.
      // `before`, `room`: pixels of the row (column) before and after i; k: how far j lies from i.
      auto bridge = [&](int step, int before, int room) {
        if (room < 1 || io::finitePoint(cloud[i + step])) return;
        int j = i + step, k = 1;
        while (!io::finitePoint(cloud[j])) {
          if (k == room || k > opt.max_hole) return;  // the row ends, or the hole is too wide
          j += step;
          ++k;
        }
        if (!keep[j] || (cloud[j].getVector3fMap() - p).norm() >= tol) return;
        const int a = i - step * std::min(opt.offset, before), b = j + step * std::min(opt.offset, room - k);
        link(i, j, unjudged(colourPixel(a, i), colourPixel(b, j)));
      };
      if (opt.max_hole > 0) {
        bridge(1, u, w - 1 - u);
        bridge(w, v, h - 1 - v);
      }
    }
  }
  if (!smooth_colour.empty()) colourEdgesOfObjects(cloud, keep, smooth_colour, opt.min_part, uf, colour_cuts, colour_edges);
  if (!shape_cuts.empty()) shapeCutsOfObjects(cloud, keep, shape_cuts, opt.min_part, uf, shape_edges);
  Pieces p = piecesOf(cloud, keep, uf);
  if (colour_cuts.empty()) return std::move(p.parts);
  // A cut between two colours that leaves a piece too small to be an object is not made: the
  // piece goes back across the cut to the part nearest its colour. Such pieces are the one-pixel
  // strips the cut leaves along a crease (the links within the normals' offset of it are cut too)
  // and pixels of one object that take its neighbour's colour where the colour image is a pixel or
  // two off the depth image; dropped, they would leave gaps in the objects beside the crease.
  UnionFind back(p.parts.size());
  const bool joined = joinSmallPieces(cloud, p, uf, colour_cuts, opt.min_part, back);
  if (creases)
    for (const auto& [a, b] : colour_cuts)
      if (back.find(p.slot[uf.find(a)]) != back.find(p.slot[uf.find(b)])) creases->emplace_back(a, b);
  return joined ? joinParts(p.parts, back) : std::move(p.parts);
}

}  // namespace ccvfh::segment
