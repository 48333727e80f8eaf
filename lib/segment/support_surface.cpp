#include "segment/support_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "segment/footprint_polygon.hpp"
#include "io/kinect_noise.hpp"
#include "segment/part_union.hpp"
#include "segment/pixel_mask.hpp"
#include "segment/plane_fit.hpp"

namespace ccvfh::segment {
namespace {

constexpr int kPlaneGridStep = 4;  // plane candidates: every 4th pixel in each direction
// An object standing at the table's edge is seen from above inside the table's outline, up to the
// noise on both: what stands more than this outside it stands on something else.
constexpr float kSupportMargin = 0.02f;
constexpr float kOutlineBand = 0.02f;
// What stands behind the table on the floor (a wall, a shelf unit, a cupboard) is seen to go on
// down past the table's edge; an object on the table ends at the table top. A part is behind the
// table when, in this share of its image columns, its surface followed down from its lowest pixel
// reaches kBelowTable under the table's plane within kBelowSteps pixels. Over every part of mOSD
// learn and dev (180) and of 60 synthetic background and cropped scenes (229 objects) the share
// of an object is 0; walls, shelves and blinds behind the table reach 0.002-0.91 (docs/segment.md,
// step 6; 0.02-0.5 lose no object on any set, lower shares drop more background).
constexpr float kBelowShare = 0.02f;
constexpr float kBelowTable = 0.02f;
constexpr int kBelowSteps = 40;
// Down a wall seen from above each pixel is a little farther; down the image on the table top,
// nearer. A step nearer than this (beyond noise) ends the walk.
constexpr float kNearerStep = 0.005f;
// Seen steeply from above, the table top under an object's foot comes nearer by less than noise
// from pixel to pixel, or goes farther. There the walk would run on over the table to its edge and
// down the edge's face, and the object would be taken for something behind the table. So this many
// pixels in a row on the table's plane (within kOnPlane of it) end the walk too. A wall going down
// past the table's edge crosses that band in fewer: 5 pixels cost the synthetic background scenes
// their walls; 10 and 20 give the same figures on every real source, 20 keeps fewer objects near
// the edge (docs/results/segmentation.md, "The table's edge and the floor").
constexpr int kLevelSteps = 10;
constexpr float kOnPlane = 0.008f;

// Planes tried beyond --max-planes when the largest ones face sideways: a corner shows two walls.
constexpr int kMaxWalls = 2;

float heightAbove(const Eigen::Vector4f& c, const pcl::PointXYZRGB& p) {
  return c[0] * p.x + c[1] * p.y + c[2] * p.z + c[3];
}

// The table's extent in its own plane: the convex hull of the support plane's connected inlier
// regions that are large enough to be a support themselves (`min_region` full-resolution pixels,
// or the largest region). Objects split the visible table into pieces, and the projector's
// shadow beside each object cuts them apart, so every sizeable piece counts; a narrow sill or a
// shelf edge at the same height is a smaller region and stays out. Traced on every kPlaneGridStep-th
// pixel (the outline needs no finer grid, and the full one costs as much as the segmentation).
std::vector<Eigen::Vector2f> supportHull(const io::Cloud& cloud, const std::vector<char>& inlier, float tolerance,
                                         int min_region, const Eigen::Vector3f& e1, const Eigen::Vector3f& e2) {
  constexpr int s = kPlaneGridStep;
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  const int gw = (w + s - 1) / s, gh = (h + s - 1) / s;
  auto pixel = [&](int gu, int gv) { return gv * s * w + gu * s; };
  UnionFind uf(static_cast<std::size_t>(gw) * gh);
  for (int gv = 0; gv < gh; ++gv)
    for (int gu = 0; gu < gw; ++gu) {
      const int i = pixel(gu, gv);
      if (!inlier[i]) continue;
      const Eigen::Vector3f p = cloud[i].getVector3fMap();
      const float tol = s * std::max(tolerance, 6.0f * io::kinectAxialSigma(p.z()));
      if (gu + 1 < gw && inlier[pixel(gu + 1, gv)] && (cloud[pixel(gu + 1, gv)].getVector3fMap() - p).norm() < tol)
        uf.unite(gv * gw + gu, gv * gw + gu + 1);
      if (gv + 1 < gh && inlier[pixel(gu, gv + 1)] && (cloud[pixel(gu, gv + 1)].getVector3fMap() - p).norm() < tol)
        uf.unite(gv * gw + gu, (gv + 1) * gw + gu);
    }
  std::vector<int> size(static_cast<std::size_t>(gw) * gh, 0);
  int largest = 0;
  for (int g = 0; g < gw * gh; ++g)
    if (inlier[pixel(g % gw, g / gw)]) largest = std::max(largest, ++size[uf.find(g)]);
  const int floor = std::min(largest, min_region / (s * s));
  std::vector<Eigen::Vector2f> pts;
  for (int g = 0; g < gw * gh; ++g)
    if (inlier[pixel(g % gw, g / gw)] && size[uf.find(g)] >= floor) {
      const Eigen::Vector3f p = cloud[pixel(g % gw, g / gw)].getVector3fMap();
      pts.emplace_back(e1.dot(p), e2.dot(p));
    }
  std::vector<Eigen::Vector2f> out;
  if (pts.size() >= 3) {
    // A few vertices do: within 5 mm of the hull is far inside the 2 cm margin, and every point
    // of every part is tested against every edge.
    out = simplifyPolygon(convexHull(pts), 0.005);
  }
  double area2 = 0;  // the orientation insideBy relies on, whatever convexHull's axes convention
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto& a = out[k];
    const auto& b = out[(k + 1) % out.size()];
    area2 += static_cast<double>(a.x()) * b.y() - static_cast<double>(b.x()) * a.y();
  }
  if (area2 < 0) std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace

float SupportOutline::insideBy(const Eigen::Vector3f& p) const {
  if (hull.size() < 3) return std::numeric_limits<float>::infinity();
  const Eigen::Vector2f q(e1.dot(p), e2.dot(p));
  float d = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2f a = hull[k], b = hull[(k + 1) % hull.size()];
    const Eigen::Vector2f e = b - a;
    const float len = e.norm();
    if (len <= 0) continue;
    d = std::min(d, (e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x())) / len);
  }
  return d;
}

float reachesBelowSupport(const io::Cloud& cloud, const std::vector<int>& part, const Eigen::Vector4f& plane,
                          float tolerance, int max_steps) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  if (part.empty() || h < 2) return 0.0f;
  int u0 = w, u1 = -1;
  for (int i : part) u0 = std::min(u0, i % w), u1 = std::max(u1, i % w);
  std::vector<int> lowest(static_cast<std::size_t>(u1 - u0 + 1), -1);  // per column, the part's lowest row
  for (int i : part) {
    int& l = lowest[static_cast<std::size_t>(i % w - u0)];
    l = std::max(l, i / w);
  }
  std::size_t columns = 0, below = 0;
  for (int u = u0; u <= u1; ++u) {
    const int v0 = lowest[static_cast<std::size_t>(u - u0)];
    if (v0 < 0) continue;
    ++columns;
    Eigen::Vector3f prev = cloud[v0 * w + u].getVector3fMap();
    int on_plane = 0;
    for (int v = v0 + 1; v < h && v <= v0 + max_steps; ++v) {
      const auto& q = cloud[v * w + u];
      if (!std::isfinite(q.z)) break;
      const Eigen::Vector3f p = q.getVector3fMap();
      if ((p - prev).norm() > std::max(tolerance, 6.0f * io::kinectAxialSigma(prev.z())) ||
          p.z() < prev.z() - kNearerStep)
        break;
      const float height = plane.head<3>().dot(p) + plane[3];
      on_plane = std::abs(height) < kOnPlane ? on_plane + 1 : 0;
      if (on_plane >= kLevelSteps) break;
      if (height < -kBelowTable) {
        ++below;
        break;
      }
      prev = p;
    }
  }
  return columns ? static_cast<float>(below) / static_cast<float>(columns) : 0.0f;
}

bool SupportOutline::seenPast(const Eigen::Vector3f& p) const {
  if (hull.size() < 3) return false;
  // Cyrus-Beck clipping of the segment from the camera's foot on the plane to p's, seen from above.
  const Eigen::Vector3f foot = -plane[3] * plane.head<3>();
  const Eigen::Vector2f a(e1.dot(foot), e2.dot(foot)), b(e1.dot(p), e2.dot(p));
  float t0 = 0, t1 = 1;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2f e = hull[(k + 1) % hull.size()] - hull[k];
    const Eigen::Vector2f inward(-e.y(), e.x());  // the hull is counter-clockwise
    const float at_a = inward.dot(a - hull[k]), along = inward.dot(b - a);
    if (std::abs(along) < 1e-12f) {
      if (at_a < 0) return false;
      continue;
    }
    const float t = -at_a / along;
    if (along > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

std::vector<std::vector<int>> partsOnSupport(const io::Cloud& cloud, std::vector<std::vector<int>> parts,
                                             const SupportOutline& outline, float tolerance, float standing_height,
                                             const std::vector<std::pair<int, int>>& shape_edges) {
  if (outline.hull.size() < 3) return parts;
  auto onSupport = [&](const std::vector<int>& part) {
    if (reachesBelowSupport(cloud, part, outline.plane, tolerance, kBelowSteps) >= kBelowShare) return false;
    // Every 4th point says as much as all of them.
    std::size_t inside = 0, tested = 0;
    for (std::size_t k = 0; k < part.size(); k += 4, ++tested)
      inside += outline.insideBy(cloud[part[k]].getVector3fMap()) >= -kSupportMargin;
    if (inside * 10 >= tested) return true;
    // Beyond the outline but standing at the table's height, where the table is not seen: on the
    // table, hidden under and around it by other objects or cut off by the image border. What is
    // seen past the table (a sill or a shelf at its height behind it) is not on it.
    std::vector<std::pair<float, int>> height;
    height.reserve(part.size());
    for (int i : part) height.emplace_back(heightAbove(outline.plane, cloud[i]), i);
    const std::size_t q = height.size() / 100;  // the lowest percentile, as a part "stands" in step 5
    std::nth_element(height.begin(), height.begin() + static_cast<std::ptrdiff_t>(q), height.end());
    return height[q].first < standing_height && !outline.seenPast(cloud[height[q].second].getVector3fMap());
  };
  std::vector<char> on(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) on[k] = onSupport(parts[k]);
  // Parts that only a shape cut set apart were one surface: a window sill and its end, blinds and
  // the wall beside them. One that does not stand on the support takes the others with it.
  const bool some_off = std::find(on.begin(), on.end(), 0) != on.end();
  if (some_off && !shape_edges.empty()) {
    std::vector<int> owner(cloud.size(), -1);
    for (std::size_t k = 0; k < parts.size(); ++k)
      for (int i : parts[k]) owner[i] = static_cast<int>(k);
    UnionFind group(parts.size());
    for (const auto& [a, b] : shape_edges)
      if (owner[a] >= 0 && owner[b] >= 0) group.unite(owner[a], owner[b]);
    std::vector<char> off(parts.size(), 0);
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (!on[k]) off[group.find(static_cast<int>(k))] = 1;
    for (std::size_t k = 0; k < parts.size(); ++k) on[k] = on[k] && !off[group.find(static_cast<int>(k))];
  }
  std::vector<std::vector<int>> out;
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (on[k]) out.push_back(std::move(parts[k]));
  return out;
}

bool facesUp(const Eigen::Vector4f& plane, const SegmentOptions& opt) {
  return -plane[1] >= std::cos(opt.max_support_tilt_deg * static_cast<float>(M_PI) / 180.0f);
}

void clearPlaneBand(const io::Cloud& cloud, const SegmentOptions& opt, const Eigen::Vector4f& plane,
                    std::vector<char>& keep) {
  PlaneFitOptions po;
  po.distance = opt.planeDistance("organized");
  po.noise_sigmas = opt.plane_noise_sigmas;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (keep[i] && std::abs(heightAbove(plane, cloud[i])) <= planeBand(po, cloud[i].z)) keep[i] = 0;
}

std::vector<PlaneModel> removeSupport(const io::Cloud& cloud, const SegmentOptions& opt, std::vector<char>& keep,
                                      SupportOutline* outline) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  const std::size_t n = cloud.size();
  std::vector<PlaneModel> planes;
  std::vector<char> support_inlier(outline && opt.within_support ? n : 0, 0);
  PlaneFitOptions po;
  po.distance = opt.planeDistance("organized");
  po.noise_sigmas = opt.plane_noise_sigmas;
  po.iterations = opt.plane_iterations;
  po.min_inliers = static_cast<std::size_t>(
      std::max(3, opt.min_plane_inliers / (kPlaneGridStep * kPlaneGridStep)));
  std::vector<PlaneModel> walls;
  // The seeds follow the attempts, so that a scene without a wall draws what it always drew.
  for (int k = 0; static_cast<int>(planes.size()) < opt.max_planes && k < opt.max_planes + kMaxWalls; ++k) {
    std::vector<int> candidates;
    for (int v = kPlaneGridStep / 2; v < h; v += kPlaneGridStep)
      for (int u = kPlaneGridStep / 2; u < w; u += kPlaneGridStep)
        if (keep[v * w + u]) candidates.push_back(v * w + u);
    po.seed = opt.seed + static_cast<std::uint64_t>(k);
    const auto plane = fitPlane(cloud, candidates, po, nullptr);
    if (!plane) break;
    // The coefficients face the camera (points above the plane are on the camera's side).
    const bool wall = !facesUp(*plane, opt);
    const bool support = !wall && planes.empty();
    // Full-resolution inliers of the refined plane are removed.
    std::size_t inliers = 0;
    const Eigen::Vector4f pc = *plane;
    const bool trace = support && !support_inlier.empty();
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      const float dist = std::abs(heightAbove(pc, cloud[i])), band = planeBand(po, cloud[i].z);
      // The outline is traced in a wider band: a table's own residuals are speckled at the
      // removal band's edge, and its outline must not fall apart with them.
      if (trace) support_inlier[i] = dist <= std::max(kOutlineBand, band);
      const bool in = dist <= band;
      keep[i] = !in;
      inliers += in;
    }
    if (inliers < static_cast<std::size_t>(opt.min_plane_inliers)) break;
    (wall ? walls : planes).push_back({*plane, inliers});
  }
  // No plane faces up (a camera looking straight down, or a wall alone): the largest plane is the
  // support, as it was before walls were told apart, without an outline (none was traced for it).
  if (planes.empty() && !walls.empty()) {
    planes.push_back(walls.front());
    walls.erase(walls.begin());
  }
  if (!planes.empty()) {
    const Eigen::Vector4f c = planes.front().coefficients;
    const float min_height = opt.minHeight("organized");  // a string compare: not once per pixel
    const int np = static_cast<int>(n);
    for (int i = nextSet(keep.data(), 0, np); i < np; i = nextSet(keep.data(), i + 1, np))
      if (heightAbove(c, cloud[i]) <= min_height) keep[i] = 0;
    if (outline && opt.within_support) {
      outline->plane = c;
      outline->e1 = c.head<3>().unitOrthogonal();
      outline->e2 = c.head<3>().cross(outline->e1);
      outline->hull = supportHull(cloud, support_inlier, opt.cluster_tolerance, opt.min_plane_inliers, outline->e1,
                                  outline->e2);
    }
  }
  // The support stays first (segments.json "plane", every later step); the walls follow it.
  planes.insert(planes.end(), walls.begin(), walls.end());
  return planes;
}

}  // namespace ccvfh::segment
