#include "segment/captured_object.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "segment/footprint_polygon.hpp"
#include "segment/part_union.hpp"
#include "segment/pixel_normals.hpp"
#include "segment/plane_fit.hpp"
#include "segment/region_growing.hpp"
#include "segment/support_surface.hpp"

namespace ccvfh::segment {
namespace {

// Up-facing, and parallel to the support: the tolerance of the segmentation's own up-facing tests.
constexpr float kUpDegrees = 15.0f;
// Seen from above, an object on a turntable stands inside its top's outline up to the noise on both
// (the support's own margin, support_surface.cpp).
constexpr float kOutlineMargin = 0.02f;

float heightOver(const Eigen::Vector4f& plane, const pcl::PointXYZRGB& p) {
  return plane.head<3>().dot(p.getVector3fMap()) + plane[3];
}

bool inBand(const Eigen::Vector4f& plane, const pcl::PointXYZRGB& p, const PlaneFitOptions& po) {
  return std::abs(heightOver(plane, p)) <= planeBand(po, p.z);
}

// The carrier's top: the largest 4-connected region of the objects' pixels in its band.
std::vector<int> topRegion(const io::Cloud& cloud, const std::vector<char>& on_objects, const Eigen::Vector4f& plane,
                           const PlaneFitOptions& po) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  std::vector<char> band(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) band[i] = on_objects[i] && inBand(plane, cloud[i], po);
  UnionFind uf(cloud.size());
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (!band[i]) continue;
      if (u + 1 < w && band[i + 1]) uf.unite(i, i + 1);
      if (v + 1 < h && band[i + w]) uf.unite(i, i + w);
    }
  std::vector<int> size(cloud.size(), 0);
  int best = -1;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!band[i]) continue;
    const int r = uf.find(static_cast<int>(i));
    if (++size[r] > (best < 0 ? 0 : size[best]) || (size[r] == size[best] && r < best)) best = r;
  }
  std::vector<int> region;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (band[i] && uf.find(static_cast<int>(i)) == best) region.push_back(static_cast<int>(i));
  return region;
}

std::vector<int> nearestTheCentre(const io::Cloud& cloud, const Segmentation& seg, double cx, double cy) {
  const int w = static_cast<int>(cloud.width);
  double best = std::numeric_limits<double>::infinity();
  const SegmentedObject* pick = nullptr;
  for (const auto& o : seg.objects) {
    double su = 0, sv = 0;
    for (int i : o.indices) {
      su += i % w;
      sv += i / w;
    }
    const double n = static_cast<double>(o.indices.size());
    const double d = std::hypot(su / n - cx, sv / n - cy);
    if (d < best) {  // ties: the larger object (objects come by size)
      best = d;
      pick = &o;
    }
  }
  return pick ? pick->indices : std::vector<int>{};
}

}  // namespace

CapturePick pickCapturedObject(const io::Cloud& cloud, const Segmentation& seg, const SegmentOptions& opt,
                               double cx, double cy) {
  CapturePick pick;
  if (!seg.support) {
    pick.reason = "no support plane found";
    return pick;
  }
  if (seg.objects.empty()) {
    pick.reason = "nothing stands on the support";
    return pick;
  }
  const std::size_t n = cloud.size();
  const Eigen::Vector4f support = seg.support->coefficients;
  const Eigen::Vector3f up = support.head<3>();
  const float up_cos = std::cos(kUpDegrees * static_cast<float>(M_PI) / 180.0f);
  const float min_height = opt.minHeight("organized");

  std::vector<char> on_objects(n, 0);
  for (const auto& o : seg.objects)
    for (int i : o.indices) on_objects[i] = 1;
  const NormalImage normals = computeNormals(cloud, opt.normal_window, on_objects, opt.normal_window + 1);
  PlaneFitOptions po;
  po.distance = opt.planeDistance("organized");
  po.noise_sigmas = opt.plane_noise_sigmas;
  // The carrier's top is level with the support (both are level), so only its height is sought: the
  // height over the support at which most of the objects' up-facing pixels lie, in 5 mm bins
  // (splitStacks' histogram, standing_parts.cpp), refined to their mean within 1 cm of it.
  constexpr float kBin = 0.005f;
  std::vector<float> up_heights;
  for (std::size_t i = 0; i < n; ++i)
    if (on_objects[i] && normals.valid(static_cast<int>(i)) && normals.at(static_cast<int>(i)).dot(up) > up_cos) {
      const float hgt = heightOver(support, cloud[i]);
      if (hgt > min_height) up_heights.push_back(hgt);
    }
  std::optional<Eigen::Vector4f> carrier;
  if (!up_heights.empty()) {
    const float highest = *std::max_element(up_heights.begin(), up_heights.end());
    std::vector<int> hist(static_cast<std::size_t>(highest / kBin) + 2, 0);
    for (float x : up_heights) ++hist[static_cast<std::size_t>(x / kBin)];
    std::size_t best = 0;
    for (std::size_t k = 1; k + 1 < hist.size(); ++k)
      if (hist[k] + hist[k + 1] > hist[best] + hist[best + 1]) best = k;
    const float centre = (best + 1) * kBin;
    double sum = 0;
    std::size_t count = 0;
    for (float x : up_heights)
      if (std::abs(x - centre) <= 0.01f) { sum += x; ++count; }
    if (count >= static_cast<std::size_t>(opt.min_plane_inliers)) {
      carrier = support;
      (*carrier)[3] -= static_cast<float>(sum / static_cast<double>(count));
    }
  }
  if (carrier) {
    const std::vector<int> region = topRegion(cloud, on_objects, *carrier, po);
    SupportOutline outline;
    outline.e1 = carrier->head<3>().unitOrthogonal();
    outline.e2 = carrier->head<3>().cross(outline.e1);
    std::vector<Eigen::Vector2f> flat;
    for (std::size_t k = 0; k < region.size(); k += 4) {
      const Eigen::Vector3f p = cloud[region[k]].getVector3fMap();
      flat.emplace_back(outline.e1.dot(p), outline.e2.dot(p));
    }
    outline.hull = convexHull(flat);
    std::vector<char> on_top(n, 0);
    for (int i : region) on_top[i] = 1;
    // What stands on the top: the objects' pixels above its band, and the patches of its band
    // cut off from the top itself (a bowl's inside bottom, walled in by the bowl).
    std::vector<char> carried(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      carried[i] = on_objects[i] && !on_top[i] &&
                   (heightOver(*carrier, cloud[i]) > min_height || inBand(*carrier, cloud[i], po)) &&
                   outline.insideBy(cloud[i].getVector3fMap()) >= -kOutlineMargin;
    LinkOptions lo;
    lo.cluster_tolerance = opt.cluster_tolerance;
    lo.concave_cos = std::cos(opt.concave_angle_deg * static_cast<float>(M_PI) / 180.0f);
    lo.offset = opt.normal_window;
    lo.min_part = static_cast<std::size_t>(opt.min_cluster_size);
    lo.support_normal = carrier->head<3>();
    for (const auto& part : connectedParts(cloud, carried, normals, lo))
      if (part.size() >= static_cast<std::size_t>(opt.min_cluster_size))
        pick.indices.insert(pick.indices.end(), part.begin(), part.end());
    if (!pick.indices.empty()) {
      std::sort(pick.indices.begin(), pick.indices.end());
      pick.rule = "on the carrier's top";
      return pick;
    }
  }
  pick.indices = nearestTheCentre(cloud, seg, cx, cy);
  pick.rule = "nearest the image centre";
  return pick;
}

}  // namespace ccvfh::segment
