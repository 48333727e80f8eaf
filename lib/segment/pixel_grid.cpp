#include "segment/pixel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/finite_point.hpp"

namespace ccvfh::segment {
namespace {

// Phase in [0, 1) of values that are integers plus one common offset: the circular mean of their
// fractional parts.
double commonPhase(const std::vector<double>& a) {
  double s = 0, c = 0;
  for (double x : a) {
    const double t = 2 * M_PI * (x - std::floor(x));
    s += std::sin(t);
    c += std::cos(t);
  }
  double p = std::atan2(s, c) / (2 * M_PI);
  return p < 0 ? p + 1 : p;
}

}  // namespace

std::optional<RecoveredGrid> recoverPixelGrid(const io::Cloud& cloud) {
  constexpr std::size_t kMinPoints = 1000;
  std::vector<int> idx;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (io::finitePoint(cloud[i]) && cloud[i].z > 0) idx.push_back(static_cast<int>(i));
  if (idx.size() < kMinPoints) return std::nullopt;
  // Neighbours in a row differ by 1/f in x/z (sometimes by a few pixels, over a hole): the median of
  // the steps between consecutive points on one row is 1/f.
  std::vector<double> steps;
  for (std::size_t k = 1; k < idx.size(); ++k) {
    const auto &a = cloud[idx[k - 1]], &b = cloud[idx[k]];
    const double dx = b.x / b.z - a.x / a.z, dy = b.y / b.z - a.y / a.z;
    if (dx > 0 && std::abs(dy) < 1e-5) steps.push_back(dx);
  }
  if (steps.size() < idx.size() / 2) return std::nullopt;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double f = 1.0 / steps[steps.size() / 2];
  if (!(f >= 100 && f <= 3000)) return std::nullopt;
  std::vector<double> us(idx.size()), vs(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const auto& p = cloud[idx[k]];
    us[k] = f * p.x / p.z;
    vs[k] = f * p.y / p.z;
  }
  const double pu = commonPhase(us), pv = commonPhase(vs);
  std::size_t off_ray = 0;
  long umin = std::numeric_limits<long>::max(), vmin = umin, umax = std::numeric_limits<long>::min(), vmax = umax;
  std::vector<long> ui(idx.size()), vi(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const double u = us[k] - pu, v = vs[k] - pv;
    ui[k] = std::lround(u);
    vi[k] = std::lround(v);
    off_ray += std::abs(u - ui[k]) > 0.1 || std::abs(v - vi[k]) > 0.1;
    umin = std::min(umin, ui[k]); umax = std::max(umax, ui[k]);
    vmin = std::min(vmin, vi[k]); vmax = std::max(vmax, vi[k]);
  }
  if (off_ray * 100 > idx.size()) return std::nullopt;
  const long w = umax - umin + 1, h = vmax - vmin + 1;
  if (w > 4096 || h > 4096) return std::nullopt;
  RecoveredGrid g;
  g.focal = static_cast<float>(f);
  g.cloud.width = static_cast<std::uint32_t>(w);
  g.cloud.height = static_cast<std::uint32_t>(h);
  g.cloud.is_dense = false;
  pcl::PointXYZRGB nan;
  nan.x = nan.y = nan.z = std::numeric_limits<float>::quiet_NaN();
  g.cloud.points.assign(static_cast<std::size_t>(w * h), nan);
  g.source.assign(static_cast<std::size_t>(w * h), -1);
  std::size_t shared = 0;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const std::size_t pixel = static_cast<std::size_t>((vi[k] - vmin) * w + (ui[k] - umin));
    if (g.source[pixel] >= 0) { ++shared; continue; }  // the first point keeps the pixel
    g.source[pixel] = idx[k];
    g.cloud.points[pixel] = cloud[idx[k]];
  }
  if (shared * 1000 > idx.size()) return std::nullopt;
  return g;
}

}  // namespace ccvfh::segment
