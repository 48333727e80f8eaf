#include "segment/support_surface.hpp"

#include <algorithm>
#include <cmath>

#include "segment/plane_fit.hpp"

namespace ccvfh::segment {
namespace {

constexpr int kPlaneGridStep = 4;  // plane candidates: every 4th pixel in each direction

float heightAbove(const Eigen::Vector4f& c, const pcl::PointXYZRGB& p) {
  return c[0] * p.x + c[1] * p.y + c[2] * p.z + c[3];
}

}  // namespace

std::vector<PlaneModel> removeSupport(const io::Cloud& cloud, const SegmentOptions& opt, std::vector<char>& keep) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  const std::size_t n = cloud.size();
  std::vector<PlaneModel> planes;
  PlaneFitOptions po;
  po.distance = opt.plane_distance;
  po.noise_sigmas = opt.plane_noise_sigmas;
  po.iterations = opt.plane_iterations;
  po.min_inliers = static_cast<std::size_t>(
      std::max(3, opt.min_plane_inliers / (kPlaneGridStep * kPlaneGridStep)));
  for (int k = 0; k < opt.max_planes; ++k) {
    std::vector<int> candidates;
    for (int v = kPlaneGridStep / 2; v < h; v += kPlaneGridStep)
      for (int u = kPlaneGridStep / 2; u < w; u += kPlaneGridStep)
        if (keep[v * w + u]) candidates.push_back(v * w + u);
    po.seed = opt.seed + static_cast<std::uint64_t>(k);
    const auto plane = fitPlane(cloud, candidates, po, nullptr);
    if (!plane) break;
    // Full-resolution inliers of the refined plane are removed.
    std::size_t inliers = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      if (std::abs(heightAbove(*plane, cloud[i])) <= planeBand(po, cloud[i].z)) {
        keep[i] = 0;
        ++inliers;
      }
    }
    if (inliers < static_cast<std::size_t>(opt.min_plane_inliers)) break;
    planes.push_back({*plane, inliers});
  }
  if (!planes.empty()) {
    const Eigen::Vector4f c = planes.front().coefficients;
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i] && heightAbove(c, cloud[i]) <= opt.min_height) keep[i] = 0;
  }
  return planes;
}

}  // namespace ccvfh::segment
