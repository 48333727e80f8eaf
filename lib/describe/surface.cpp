#include "describe/surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace ccvfh::describe {

Surface finiteSurface(const io::LoadedCloud& cloud, bool use_pixels) {
  Surface s;
  const auto& pts = cloud.cloud->points;
  s.points.reserve(pts.size());
  const bool washington = use_pixels && cloud.has_pixels && cloud.pixel_x.size() == pts.size();
  // An organised cloud (a Kinect frame, or an object ccvfh-segment cut out of one) is its own
  // pixel grid: point i sits at (i % width, i / width).
  const std::uint32_t width = cloud.cloud->width;
  const bool organised = use_pixels && !washington && cloud.cloud->height > 1 && width > 0 &&
                         static_cast<std::size_t>(width) * cloud.cloud->height == pts.size();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    s.points.emplace_back(p.x, p.y, p.z);
    if (washington) {
      s.pixel_x.push_back(cloud.pixel_x[i]);
      s.pixel_y.push_back(cloud.pixel_y[i]);
    } else if (organised) {
      s.pixel_x.push_back(static_cast<std::int32_t>(i % width));
      s.pixel_y.push_back(static_cast<std::int32_t>(i / width));
    }
  }
  // A Kinect frame at 640 x 480 has f = 570-580, a half-size one 285; the pixel window must match.
  if (organised) s.focal_pixels = fitFocalPixels(s, kWashingtonFocalPixels);
  return s;
}

float fitFocalPixels(const Surface& s, float fallback) {
  const std::size_t n = s.points.size();
  if (n < 2 || s.pixel_x.size() != n) return fallback;
  // Centred sums in double, in point order: the same answer for the same cloud on any machine.
  double mu = 0, mv = 0, ma = 0, mb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = s.points[i];
    mu += s.pixel_x[i]; mv += s.pixel_y[i];
    ma += p.x() / p.z(); mb += p.y() / p.z();
  }
  mu /= n; mv /= n; ma /= n; mb /= n;
  double cross = 0, square = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = s.points[i];
    const double a = p.x() / p.z() - ma, b = p.y() / p.z() - mb;
    cross += (s.pixel_x[i] - mu) * a + (s.pixel_y[i] - mv) * b;
    square += a * a + b * b;
  }
  if (!(square > 0)) return fallback;
  const double f = cross / square;
  return std::isfinite(f) && f >= 50 && f <= 20000 ? static_cast<float>(f) : fallback;
}

Surface voxelDownsample(const Surface& s, float leaf) {
  if (!(leaf > 0.0f) || s.points.empty()) return s;
  Eigen::Vector3f lo = s.points[0];
  for (const auto& p : s.points) lo = lo.cwiseMin(p);
  // Accumulate in double per voxel; std::map keeps voxel-index order, independent of input order.
  std::map<std::array<std::int64_t, 3>, std::pair<Eigen::Vector3d, std::size_t>> voxels;
  for (const auto& p : s.points) {
    const Eigen::Vector3f q = (p - lo) / leaf;
    const std::array<std::int64_t, 3> key{static_cast<std::int64_t>(std::floor(q.x())),
                                          static_cast<std::int64_t>(std::floor(q.y())),
                                          static_cast<std::int64_t>(std::floor(q.z()))};
    auto& v = voxels[key];
    if (v.second == 0) v.first.setZero();
    v.first += p.cast<double>();
    ++v.second;
  }
  Surface out;
  out.points.reserve(voxels.size());
  for (const auto& [key, v] : voxels) out.points.push_back((v.first / static_cast<double>(v.second)).cast<float>());
  return out;
}

NeighbourSearch::Mode chooseMode(const Surface& s, bool allow_pixels) {
  return allow_pixels && s.hasPixels() ? NeighbourSearch::Mode::kPixel : NeighbourSearch::Mode::kGrid;
}

NeighbourSearch::NeighbourSearch(const Surface& s, const std::vector<std::uint8_t>& active, float radius, Mode mode)
    : s_(s), radius_(radius), radius2_(radius * radius), mode_(mode) {
  if (!(radius > 0.0f)) throw std::logic_error("NeighbourSearch: radius must be > 0");
  const std::size_t n = s.points.size();
  auto isActive = [&](std::size_t i) { return active.empty() || active[i] != 0; };
  if (mode_ == Mode::kPixel) {
    if (!s.hasPixels()) throw std::logic_error("NeighbourSearch: pixel mode without pixels");
    int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
    for (std::size_t i = 0; i < n; ++i) {
      if (!isActive(i) || s.pixel_x[i] < 0 || s.pixel_y[i] < 0) continue;
      x0 = std::min(x0, s.pixel_x[i]); x1 = std::max(x1, s.pixel_x[i]);
      y0 = std::min(y0, s.pixel_y[i]); y1 = std::max(y1, s.pixel_y[i]);
    }
    if (x0 > x1 || static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1) > 16'000'000LL) {
      mode_ = Mode::kGrid;  // no usable pixels (or absurd ones): fall back to the exact grid
    } else {
      px0_ = x0; py0_ = y0; pw_ = x1 - x0 + 1; ph_ = y1 - y0 + 1;
      image_.assign(static_cast<std::size_t>(pw_) * ph_, PixelCell{Eigen::Vector3f::Zero(), -1});
      for (std::size_t i = 0; i < n; ++i) {
        if (!isActive(i) || s.pixel_x[i] < 0 || s.pixel_y[i] < 0) continue;
        auto& slot = image_[static_cast<std::size_t>(s.pixel_y[i] - py0_) * pw_ + (s.pixel_x[i] - px0_)];
        if (slot.index < 0) slot = {s.points[i], static_cast<std::int32_t>(i)};  // duplicate pixel: the first point wins
        else shared_pixels_ = true;
      }
      return;
    }
  }
  // Grid: cubes of edge >= radius / 2, at most 128^3 cells (a far outlier widens the cubes,
  // which costs time, never correctness).
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!isActive(i)) continue;
    lo = lo.cwiseMin(s.points[i]);
    hi = hi.cwiseMax(s.points[i]);
    ++count;
  }
  if (count == 0) { nx_ = ny_ = nz_ = 1; origin_.setZero(); cell_start_.assign(2, 0); return; }
  const Eigen::Vector3f ext = hi - lo;
  cell_ = std::max({radius * 0.5f, ext.maxCoeff() / 127.0f, 1e-6f});
  reach_ = static_cast<int>(std::ceil(radius / cell_));
  origin_ = lo;
  nx_ = static_cast<int>(ext.x() / cell_) + 1;
  ny_ = static_cast<int>(ext.y() / cell_) + 1;
  nz_ = static_cast<int>(ext.z() / cell_) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::vector<std::uint32_t> cell_of(n, 0);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!isActive(i)) continue;
    const Eigen::Vector3f q = (s.points[i] - origin_) / cell_;
    const int cx = std::min(static_cast<int>(q.x()), nx_ - 1), cy = std::min(static_cast<int>(q.y()), ny_ - 1),
              cz = std::min(static_cast<int>(q.z()), nz_ - 1);
    cell_of[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(cx) * ny_ + cy) * nz_ + cz);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(count);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (isActive(i)) sorted_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace ccvfh::describe
