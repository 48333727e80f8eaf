#include "describe/cvfh.hpp"

#include <algorithm>
#include <cmath>

#include "io/input_error.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::describe {
namespace {


std::size_t binOf(double unit, std::size_t bins) {
  // unit in [0, 1]; 1 itself (and rounding just above) goes to the last bin.
  const double b = std::floor(unit * static_cast<double>(bins));
  if (!(b > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(b), bins - 1);
}

struct PairFeatures {
  float theta, cos_alpha, cos_phi, distance;
};

// Pair features of (p1, n1) and (p2, n2), Rusu et al. 2008/2009 (PFH/FPFH): the Darboux frame
// u = n_s, v = d x u / |d x u|, w = u x v is built at the point whose normal makes the smaller
// angle with the line between the two (so the pair gives the same features in either order).
bool pairFeatures(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                  const Eigen::Vector3f& n2, PairFeatures& f) {
  Eigen::Vector3f d = p2 - p1;
  f.distance = d.norm();
  if (!(f.distance > 0.0f)) return false;
  const float a1 = n1.dot(d) / f.distance, a2 = n2.dot(d) / f.distance;
  Eigen::Vector3f u = n1, target = n2;
  f.cos_phi = a1;
  if (std::acos(std::fabs(a1)) > std::acos(std::fabs(a2))) {
    u = n2;
    target = n1;
    d = -d;
    f.cos_phi = -a2;
  }
  Eigen::Vector3f v = d.cross(u);
  const float vn = v.norm();
  if (!(vn > 0.0f)) return false;
  v /= vn;
  const Eigen::Vector3f w = u.cross(v);
  f.cos_alpha = v.dot(target);
  f.theta = std::atan2(w.dot(target), u.dot(target));
  return std::isfinite(f.theta) && std::isfinite(f.cos_alpha) && std::isfinite(f.cos_phi);
}

void normaliseBlock(const std::array<std::uint32_t, kCvfhSize>& counts, std::size_t begin, std::size_t size,
                    CvfhHistogram& out) {
  std::uint64_t total = 0;
  for (std::size_t i = begin; i < begin + size; ++i) total += counts[i];
  for (std::size_t i = begin; i < begin + size; ++i)
    out[i] = total ? static_cast<float>(100.0 * counts[i] / static_cast<double>(total)) : 0.0f;
}

}  // namespace

void CvfhOptions::check() const {
  if (!(eps_angle > 0.0f && eps_angle < 3.1416f)) throw io::InputError("--eps-angle must be in (0, pi) radians");
  if (!(curvature_threshold > 0.0f)) throw io::InputError("--curvature-threshold must be > 0");
  if (!(cluster_tolerance > 0.0f)) throw io::InputError("--cluster-tolerance must be > 0 (metres)");
  if (!(region_normal_radius > 0.0f)) throw io::InputError("--region-normal-radius must be > 0 (metres)");
  if (min_region_points < 1) throw io::InputError("--min-region-points must be >= 1");
}

CvfhHistogram vfhAbout(const Surface& s, const SurfaceNormals& normals, const Eigen::Vector3f& centroid,
                       const Eigen::Vector3f& normal, bool pcl_angle_binning) {
  std::array<std::uint32_t, kCvfhSize> counts{};
  const std::size_t n = s.points.size();
  // Shape distribution: distances normalised by the largest distance of any point to the
  // reference (Aldoma 2011, the SDC; PCL uses the same maximum).
  double max_d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!normals.finite(i)) continue;
    max_d2 = std::max(max_d2, static_cast<double>((s.points[i] - centroid).squaredNorm()));
  }
  const double max_d = std::sqrt(max_d2);
  const Eigen::Vector3f to_camera = (-centroid).normalized();  // viewpoint at the camera origin
  constexpr std::size_t f2_at = kAngleBins, f3_at = 2 * kAngleBins, sdc_at = 3 * kAngleBins,
                        vp_at = 3 * kAngleBins + kShapeBins;
  for (std::size_t i = 0; i < n; ++i) {
    if (!normals.finite(i)) continue;
    const Eigen::Vector3f& ni = normals.normal[i];
    const double cos_beta = std::clamp(static_cast<double>(ni.dot(to_camera)), -1.0, 1.0);
    ++counts[vp_at + binOf((cos_beta + 1.0) * 0.5, kViewpointBins)];
    PairFeatures f{};
    if (!pairFeatures(centroid, normal, s.points[i], ni, f)) continue;
    ++counts[binOf((f.theta + kPi) / (2.0 * kPi), kAngleBins)];
    if (pcl_angle_binning) {
      ++counts[f2_at + binOf((f.cos_alpha + kPi) / (2.0 * kPi), kAngleBins)];
      ++counts[f3_at + binOf((f.cos_phi + kPi) / (2.0 * kPi), kAngleBins)];
    } else {
      ++counts[f2_at + binOf((f.cos_alpha + 1.0) * 0.5, kAngleBins)];
      ++counts[f3_at + binOf((f.cos_phi + 1.0) * 0.5, kAngleBins)];
    }
    ++counts[sdc_at + binOf(max_d > 0.0 ? f.distance / max_d : 0.0, kShapeBins)];
  }
  CvfhHistogram out{};
  normaliseBlock(counts, 0, kAngleBins, out);
  normaliseBlock(counts, f2_at, kAngleBins, out);
  normaliseBlock(counts, f3_at, kAngleBins, out);
  normaliseBlock(counts, sdc_at, kShapeBins, out);
  normaliseBlock(counts, vp_at, kViewpointBins, out);
  return out;
}

CvfhHistogram vfhWhole(const Surface& s, const SurfaceNormals& normals, bool pcl_angle_binning) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!normals.finite(i)) continue;
    c += s.points[i].cast<double>();
    m += normals.normal[i].cast<double>();
    ++k;
  }
  if (k == 0) return CvfhHistogram{};
  c /= static_cast<double>(k);
  if (m.norm() > 0.0) m.normalize();
  return vfhAbout(s, normals, c.cast<float>(), m.cast<float>(), pcl_angle_binning);
}

std::vector<std::vector<std::uint32_t>> smoothRegions(const Surface& s, const SurfaceNormals& normals,
                                                      const CvfhOptions& opt, NeighbourSearch::Mode mode,
                                                      SurfaceNormals* region_normals_out) {
  const std::size_t n = s.points.size();
  // Aldoma 2011: regions grow over low-curvature points only; their normals are re-estimated
  // from low-curvature neighbours, so that edges do not bend them.
  std::vector<std::uint8_t> smooth(n, 0);
  std::size_t smooth_count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (normals.finite(i) && normals.curvature[i] <= opt.curvature_threshold) { smooth[i] = 1; ++smooth_count; }
  std::vector<std::vector<std::uint32_t>> regions;
  if (smooth_count < opt.min_region_points) return regions;
  SurfaceNormals rn = estimateNormals(s, smooth, opt.region_normal_radius, mode, &normals);
  const NeighbourSearch search(s, smooth, opt.cluster_tolerance, mode);
  const float cos_eps = std::cos(opt.eps_angle);
  std::vector<std::uint8_t> done(n, 0);
  // A neighbour can join a region only while it is in none and has a normal.
  std::vector<std::uint8_t> closed(n, 0);
  for (std::size_t i = 0; i < n; ++i) closed[i] = !rn.finite(i);
  auto isClosed = [&](std::uint32_t j) { return closed[j] != 0; };
  std::vector<std::uint8_t> member(n, 0);
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (!smooth[seed] || done[seed]) continue;
    done[seed] = closed[seed] = 1;
    std::vector<std::uint32_t> queue{static_cast<std::uint32_t>(seed)};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t i = queue[q];
      if (!rn.finite(i)) continue;  // no normal: cannot vouch for any neighbour
      const Eigen::Vector3f& ni = rn.normal[i];
      search.visitUnless(i, isClosed, [&](std::uint32_t j, const Eigen::Vector3f&) {
        if (ni.dot(rn.normal[j]) > cos_eps) {
          done[j] = closed[j] = 1;
          queue.push_back(j);
        }
      });
    }
    if (queue.size() >= opt.min_region_points) {
      // In index order by one pass over the points rather than a sort: a region holds up to
      // every point of the object, and sorting it took 1.3 % of describing the chain's objects.
      for (const std::uint32_t j : queue) member[j] = 1;
      std::size_t k = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (member[j]) {
          member[j] = 0;
          queue[k++] = static_cast<std::uint32_t>(j);
        }
      regions.push_back(std::move(queue));
    }
  }
  if (region_normals_out) *region_normals_out = std::move(rn);
  return regions;
}

CvfhResult computeCvfh(const Surface& s, const SurfaceNormals& normals, const CvfhOptions& opt,
                       NeighbourSearch::Mode region_mode) {
  opt.check();
  CvfhResult result;
  SurfaceNormals rn;
  const auto regions = smoothRegions(s, normals, opt, region_mode, &rn);
  for (const auto& r : regions) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    for (const std::uint32_t i : r) {
      c += s.points[i].cast<double>();
      if (rn.finite(i)) m += rn.normal[i].cast<double>();
    }
    CvfhRegion region;
    region.points = r.size();
    region.centroid = (c / static_cast<double>(r.size())).cast<float>();
    if (!(m.norm() > 0.0)) continue;  // normals cancel out: no direction to describe from
    region.normal = m.normalized().cast<float>();
    // Each region's histogram covers the whole surface, seen from the region's frame (Aldoma 2011).
    region.histogram = vfhAbout(s, normals, region.centroid, region.normal, opt.pcl_angle_binning);
    result.regions.push_back(region);
  }
  if (result.regions.empty()) {
    result.whole_surface = true;
    CvfhRegion whole;
    whole.histogram = vfhWhole(s, normals, opt.pcl_angle_binning);
    result.regions.push_back(whole);
  }
  return result;
}

}  // namespace ccvfh::describe
