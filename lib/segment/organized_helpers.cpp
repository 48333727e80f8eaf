#include "segment/organized_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "segment/kinect_noise.hpp"

namespace ccvfh::segment {
namespace {

bool finite(const pcl::PointXYZRGB& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Summed-area table of x, y, z and count over the finite points of a window of the frame,
// coordinates relative to the window's first point so that double sums stay exact enough.
struct Integral {
  int u0 = 0, v0 = 0, w = 0, h = 0;
  std::vector<Eigen::Vector4d> s;  // (w+1) x (h+1)
  Eigen::Vector4d rect(int a0, int b0, int a1, int b1) const {  // inclusive frame pixels, clamped
    a0 = std::max(a0 - u0, 0); b0 = std::max(b0 - v0, 0);
    a1 = std::min(a1 - u0, w - 1); b1 = std::min(b1 - v0, h - 1);
    if (a0 > a1 || b0 > b1) return Eigen::Vector4d::Zero();
    const int W = w + 1;
    return s[(b1 + 1) * W + (a1 + 1)] - s[b0 * W + (a1 + 1)] - s[(b1 + 1) * W + a0] + s[b0 * W + a0];
  }
};

Integral integrate(const io::Cloud& cloud, int u0, int v0, int u1, int v1) {
  Integral in;
  in.u0 = u0; in.v0 = v0;
  in.w = u1 - u0 + 1;
  in.h = v1 - v0 + 1;
  const int W = in.w + 1, fw = static_cast<int>(cloud.width);
  in.s.assign(static_cast<std::size_t>(W) * (in.h + 1), Eigen::Vector4d::Zero());
  for (int v = 0; v < in.h; ++v) {
    Eigen::Vector4d row = Eigen::Vector4d::Zero();
    for (int u = 0; u < in.w; ++u) {
      const auto& p = cloud[(v + v0) * fw + (u + u0)];
      if (finite(p)) row += Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      in.s[(v + 1) * W + (u + 1)] = in.s[v * W + (u + 1)] + row;
    }
  }
  return in;
}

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
std::vector<std::vector<int>> joinParts(const std::vector<std::vector<int>>& parts, UnionFind& uf) {
  std::vector<std::vector<int>> merged(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    auto& dst = merged[uf.find(static_cast<int>(k))];
    dst.insert(dst.end(), parts[k].begin(), parts[k].end());
  }
  std::vector<std::vector<int>> out;
  for (auto& m : merged)
    if (!m.empty()) {
      std::sort(m.begin(), m.end());
      out.push_back(std::move(m));
    }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.front() < y.front(); });
  return out;
}

}  // namespace

NormalImage computeNormals(const io::Cloud& cloud, int r, const std::vector<char>& wanted, int margin) {
  NormalImage ni;
  ni.width = static_cast<int>(cloud.width);
  ni.height = static_cast<int>(cloud.height);
  const int w = ni.width, h = ni.height;
  int bu0 = w, bv0 = h, bu1 = -1, bv1 = -1;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (wanted[v * w + u]) {
        bu0 = std::min(bu0, u); bu1 = std::max(bu1, u);
        bv0 = std::min(bv0, v); bv1 = std::max(bv1, v);
      }
  if (bu1 < 0) return ni;
  ni.u0 = std::max(0, bu0 - margin); ni.v0 = std::max(0, bv0 - margin);
  ni.u1 = std::min(w - 1, bu1 + margin); ni.v1 = std::min(h - 1, bv1 + margin);
  const int ww = ni.u1 - ni.u0 + 1, wh = ni.v1 - ni.v0 + 1;
  ni.normal.assign(static_cast<std::size_t>(ww) * wh, Eigen::Vector3f::Zero());
  ni.valid_.assign(static_cast<std::size_t>(ww) * wh, 0);
  // The sums need the window's own neighbours too.
  const Integral in = integrate(cloud, std::max(0, ni.u0 - r), std::max(0, ni.v0 - r), std::min(w - 1, ni.u1 + r),
                                std::min(h - 1, ni.v1 + r));
  for (int v = ni.v0; v <= ni.v1; ++v) {
    for (int u = ni.u0; u <= ni.u1; ++u) {
      const auto& p = cloud[v * w + u];
      if (!finite(p)) continue;
      const Eigen::Vector3d c(p.x, p.y, p.z);
      // A side whose mean is far from the centre in depth straddles a jump: use the centre.
      const double jump = 4.0 * r * p.z / 570.3 + 0.02;
      auto side = [&](int a0, int b0, int a1, int b1) -> Eigen::Vector3d {
        const Eigen::Vector4d s = in.rect(a0, b0, a1, b1);
        if (s[3] < 1) return c;
        const Eigen::Vector3d m = s.head<3>() / s[3];
        return std::abs(m.z() - c.z()) > jump ? c : m;
      };
      const int q = std::max(1, r / 2);
      const Eigen::Vector3d tx = side(u + 1, v - q, u + r, v + q) - side(u - r, v - q, u - 1, v + q);
      const Eigen::Vector3d ty = side(u - q, v + 1, u + q, v + r) - side(u - q, v - r, u + q, v - 1);
      Eigen::Vector3d nrm = tx.cross(ty);
      const double len = nrm.norm();
      if (!(len > 1e-12)) continue;
      nrm /= len;
      if (nrm.dot(c) > 0) nrm = -nrm;  // towards the camera
      const std::size_t k = static_cast<std::size_t>(v - ni.v0) * ww + (u - ni.u0);
      ni.normal[k] = nrm.cast<float>();
      ni.valid_[k] = 1;
    }
  }
  return ni;
}

float linkTolerance(const LinkOptions& opt, float z) {
  // 6 sigma of the axial noise: two samples of one surface differ by up to ~2 x 3 sigma.
  return std::max(opt.cluster_tolerance, 6.0f * kinectAxialSigma(z));
}

std::vector<std::vector<int>> connectedParts(const io::Cloud& cloud, const std::vector<char>& keep,
                                             const NormalImage& ni, const LinkOptions& opt,
                                             std::vector<std::pair<int, int>>* creases) {
  const int w = ni.width, h = ni.height;
  const float kFacesUpCos = std::cos(15.0f * static_cast<float>(M_PI) / 180.0f);
  UnionFind uf(cloud.size());
  auto concave = [&](int a, int b) {
    if (!ni.valid(a) || !ni.valid(b)) return false;
    const Eigen::Vector3f& na = ni.at(a);
    const Eigen::Vector3f& nb = ni.at(b);
    if (na.dot(nb) >= opt.concave_cos) return false;
    if (std::max(na.dot(opt.support_normal), nb.dot(opt.support_normal)) < kFacesUpCos) return false;
    const Eigen::Vector3f d = cloud[a].getVector3fMap() - cloud[b].getVector3fMap();
    // Convexity test of Stein et al., "Object Partitioning using Local Convexity" (CVPR 2014):
    // with normals towards the viewer, (n_a - n_b) . (x_a - x_b) > 0 for a convex edge.
    return (na - nb).dot(d) < 0 && d.norm() < 0.15f;
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (!keep[i]) continue;
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      const float tol = linkTolerance(opt, p.z());
      if (u + 1 < w && keep[i + 1] && (cloud[i + 1].getVector3fMap() - p).norm() < tol) {
        const int a = v * w + std::max(0, u - opt.offset), b = v * w + std::min(w - 1, u + 1 + opt.offset);
        if (!concave(a, b)) uf.unite(i, i + 1);
        else if (creases) creases->emplace_back(i, i + 1);
      }
      if (v + 1 < h && keep[i + w] && (cloud[i + w].getVector3fMap() - p).norm() < tol) {
        const int a = std::max(0, v - opt.offset) * w + u, b = std::min(h - 1, v + 1 + opt.offset) * w + u;
        if (!concave(a, b)) uf.unite(i, i + w);
        else if (creases) creases->emplace_back(i, i + w);
      }
    }
  }
  std::vector<int> slot(cloud.size(), -1);
  std::vector<std::vector<int>> parts;
  for (int i = 0; i < static_cast<int>(cloud.size()); ++i) {
    if (!keep[i]) continue;
    const int root = uf.find(i);
    if (slot[root] < 0) {
      slot[root] = static_cast<int>(parts.size());
      parts.emplace_back();
    }
    parts[slot[root]].push_back(i);
  }
  return parts;
}

std::vector<std::vector<int>> rejoinStandingParts(const io::Cloud& cloud, std::vector<std::vector<int>> parts,
                                                  const std::vector<std::pair<int, int>>& creases,
                                                  const Eigen::Vector4f& support, float standing_height,
                                                  const NormalImage* normals) {
  (void)creases;
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  std::vector<int> owner(cloud.size(), -1);
  std::vector<char> standing(parts.size(), 0);
  std::vector<float> top(parts.size(), 0), bottom(parts.size(), 0);
  // Table-plane coordinates for footprints.
  const Eigen::Vector3f n = support.head<3>();
  const Eigen::Vector3f e1 = n.unitOrthogonal(), e2 = n.cross(e1);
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
  std::map<std::pair<int, int>, int> touching;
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
        if (down >= 0) { ++touching[{std::min(a, down), std::max(a, down)}]; break; }
      }
    }
  auto footprint = [&](const std::vector<int>& part) {
    std::vector<cv::Point2f> pts;
    pts.reserve(part.size());
    for (int i : part) {
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      pts.emplace_back(e1.dot(p), e2.dot(p));
    }
    return pts;
  };
  UnionFind uf(parts.size());
  const float up_cos = std::cos(15.0f * static_cast<float>(M_PI) / 180.0f);
  auto meanDepth = [&](int k) {
    double z = 0;
    for (int i : parts[k]) z += cloud[i].z;
    return static_cast<float>(z / static_cast<double>(parts[k].size()));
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
  for (const auto& [pair, count] : touching) {
    if (count < 5) continue;
    if (normals && standing[pair.first] != standing[pair.second]) {
      const int hanging = standing[pair.first] ? pair.second : pair.first;
      const int other = hanging == pair.first ? pair.second : pair.first;
      // A part seen behind the other may just have its bottom hidden by it: only a part level
      // with or in front of the other can be judged unsupported.
      if (meanDepth(hanging) <= meanDepth(other) + 0.03f && !supports(other, bottom[hanging]))
        uf.unite(pair.first, pair.second);
      continue;
    }
    if (!standing[pair.first] || !standing[pair.second]) continue;
    const int big = parts[pair.first].size() >= parts[pair.second].size() ? pair.first : pair.second;
    const int small = big == pair.first ? pair.second : pair.first;
    std::vector<cv::Point2f> hull;
    cv::convexHull(footprint(parts[big]), hull);
    std::size_t inside = 0;
    const auto pts = footprint(parts[small]);
    for (const auto& p : pts) inside += cv::pointPolygonTest(hull, p, false) >= 0;
    // Two solid objects cannot share floor space: a part standing inside another's footprint is
    // its inside (a bowl's inner wall, a bottle's grip), not a second object.
    // An open container's inside and outside end at the same rim (see the header for the caveat).
    const bool same_rim = std::abs(top[pair.first] - top[pair.second]) < 0.01f && count >= 20;
    if (inside >= 0.8 * pts.size() || same_rim) uf.unite(pair.first, pair.second);
  }
  return joinParts(parts, uf);
}

std::vector<std::vector<int>> splitStacks(const io::Cloud& cloud, const NormalImage& ni,
                                          std::vector<std::vector<int>> parts, const Eigen::Vector4f& support,
                                          std::size_t min_size) {
  constexpr float kBin = 0.005f;            // height histogram bin
  constexpr float kMinCarrierHeight = 0.03f;  // the carrier's top is above the removed table band
  constexpr float kAbove = 0.02f;            // the carried object must rise this far above h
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
    // a lower box is not a new carrier).
    std::vector<float> sorted = height;
    const std::size_t q = sorted.size() / 100;
    std::nth_element(sorted.begin(), sorted.begin() + q, sorted.end());
    const float base = sorted[q];
    float split = -1;
    for (std::size_t b = 0; b + 1 < hist.size(); ++b) {
      const float h = (b + 1) * kBin;  // upper edge of the bin
      if (h < std::max(kMinCarrierHeight, base + 0.015f) || hist[b] + hist[b + 1] < static_cast<int>(min_size))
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
      if (above >= min_size && below >= min_size) { split = cut; break; }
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

std::vector<std::vector<int>> mergeOccludedParts(const io::Cloud& cloud, const NormalImage& ni,
                                                 std::vector<std::vector<int>> parts,
                                                 const LinkOptions& opt) {
  (void)opt;
  const int w = ni.width, h = ni.height;
  std::vector<int> owner(cloud.size(), -1);
  for (std::size_t k = 0; k < parts.size(); ++k)
    for (int i : parts[k]) owner[i] = static_cast<int>(k);
  const float max_sin = std::sin(20.0f * static_cast<float>(M_PI) / 180.0f);
  std::map<std::pair<int, int>, int> votes;

  // One scanline (a row or a column) as a list of pixel indices.
  std::vector<int> line;
  auto scan = [&]() {
    // Last pixel position (in `line`) of each part seen so far on this line, most recent last.
    std::vector<std::pair<int, int>> open;  // (part, position)
    for (int pos = 0; pos < static_cast<int>(line.size()); ++pos) {
      const int i = line[pos];
      const int b = owner[i];
      if (b < 0) continue;
      const bool continues = pos > 0 && owner[line[pos - 1]] == b;
      if (!continues) {
        const auto& pb = cloud[i];
        for (auto it = open.rbegin(); it != open.rend(); ++it) {
          const int a = it->first;
          if (a == b) break;
          const auto& pa = cloud[line[it->second]];
          const float front = std::min(pa.z, pb.z) - std::max(0.01f, 3.0f * kinectAxialSigma(pa.z));
          bool occluded = true, any_front = false;
          for (int g = it->second + 1; g < pos && occluded; ++g) {
            const auto& pg = cloud[line[g]];
            if (!finite(pg)) continue;
            if (pg.z < front) any_front = true;
            else occluded = false;
          }
          if (!occluded) break;  // something at the same depth or behind separates them
          if (!any_front) continue;
          const int ia = line[it->second];
          if (!ni.valid(ia) || !ni.valid(i)) continue;
          const Eigen::Vector3f chord = pb.getVector3fMap() - pa.getVector3fMap();
          const float len = chord.norm();
          const float slack = max_sin * len + 3.0f * kinectAxialSigma(pa.z);
          if (std::abs(ni.at(ia).dot(chord)) < slack && std::abs(ni.at(i).dot(chord)) < slack)
            ++votes[{std::min(a, b), std::max(a, b)}];
        }
      }
      // Track this part's latest pixel.
      auto found = std::find_if(open.begin(), open.end(), [&](const auto& e) { return e.first == b; });
      if (found != open.end()) open.erase(found);
      open.emplace_back(b, pos);
    }
  };
  for (int v = 0; v < h; ++v) {
    line.clear();
    for (int u = 0; u < w; ++u) line.push_back(v * w + u);
    scan();
  }
  for (int u = 0; u < w; ++u) {
    line.clear();
    for (int v = 0; v < h; ++v) line.push_back(v * w + u);
    scan();
  }

  constexpr int kMinVotes = 5;  // scanlines; one or two can be chance alignments
  UnionFind uf(parts.size());
  for (const auto& [pair, count] : votes)
    if (count >= kMinVotes) uf.unite(pair.first, pair.second);
  return joinParts(parts, uf);
}

}  // namespace ccvfh::segment
