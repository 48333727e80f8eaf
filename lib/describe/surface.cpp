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
  const bool pixels = use_pixels && cloud.has_pixels && cloud.pixel_x.size() == pts.size();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    s.points.emplace_back(p.x, p.y, p.z);
    if (pixels) {
      s.pixel_x.push_back(cloud.pixel_x[i]);
      s.pixel_y.push_back(cloud.pixel_y[i]);
    }
  }
  return s;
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

void NeighbourSearch::find(std::size_t i, std::vector<std::uint32_t>& out) const {
  if (mode_ == Mode::kPixel) findPixel(i, out);
  else findGrid(i, out);
}

void NeighbourSearch::findGrid(std::size_t i, std::vector<std::uint32_t>& out) const {
  const Eigen::Vector3f& p = s_.points[i];
  const Eigen::Vector3f q = (p - origin_) / cell_;
  const int cx = static_cast<int>(std::floor(q.x())), cy = static_cast<int>(std::floor(q.y())),
            cz = static_cast<int>(std::floor(q.z()));
  const int z0 = std::max(cz - reach_, 0), z1 = std::min(cz + reach_, nz_ - 1);
  if (z0 > z1) return;
  for (int x = std::max(cx - reach_, 0); x <= std::min(cx + reach_, nx_ - 1); ++x)
    for (int y = std::max(cy - reach_, 0); y <= std::min(cy + reach_, ny_ - 1); ++y) {
      // The z-neighbours of one (x, y) column are consecutive cells: one contiguous range.
      const std::size_t base = (static_cast<std::size_t>(x) * ny_ + y) * nz_;
      for (std::uint32_t k = cell_start_[base + z0]; k < cell_start_[base + z1 + 1]; ++k) {
        const std::uint32_t j = sorted_[k];
        if ((s_.points[j] - p).squaredNorm() <= radius2_) out.push_back(j);
      }
    }
}

void NeighbourSearch::findPixel(std::size_t i, std::vector<std::uint32_t>& out) const {
  const Eigen::Vector3f& p = s_.points[i];
  const int u = s_.pixel_x[i] - px0_, v = s_.pixel_y[i] - py0_;
  if (s_.pixel_x[i] < 0 || s_.pixel_y[i] < 0 || u < 0 || v < 0 || u >= pw_ || v >= ph_) {
    return;  // a point without a pixel has no neighbourhood here (its normal stays undefined)
  }
  const float depth = std::max(p.z(), 1e-3f);
  const int half = std::clamp(static_cast<int>(std::ceil(radius_ * kWashingtonFocalPixels / depth)), 1, 200);
  const int stride = std::max(1, (half + kMaxHalfSamples - 1) / kMaxHalfSamples);
  const int steps = half / stride;
  auto consider = [&](int x, int y) {
    if (x < 0 || x >= pw_ || y < 0 || y >= ph_) return;
    const PixelCell& c = image_[static_cast<std::size_t>(y) * pw_ + x];
    if (c.index >= 0 && (c.point - p).squaredNorm() <= radius2_) out.push_back(static_cast<std::uint32_t>(c.index));
  };
  // The samples inside the image, in the same order as testing every one of them: rows from
  // top to bottom, left to right.
  const int dy0 = std::max(-steps, -(v / stride)), dy1 = std::min(steps, (ph_ - 1 - v) / stride);
  const int dx0 = std::max(-steps, -(u / stride)), dx1 = std::min(steps, (pw_ - 1 - u) / stride);
  for (int dy = dy0; dy <= dy1; ++dy) {
    const PixelCell* row = image_.data() + static_cast<std::size_t>(v + dy * stride) * pw_ + u;
    for (int dx = dx0; dx <= dx1; ++dx) {
      const PixelCell& c = row[dx * stride];
      if (c.index >= 0 && (c.point - p).squaredNorm() <= radius2_) out.push_back(static_cast<std::uint32_t>(c.index));
    }
  }
  // The strided samples alone reach only the pixels congruent to (u, v) modulo the stride: a
  // region grown over them would split into stride^2 interleaved lattices. The 8 adjacent
  // pixels join the lattices.
  if (stride > 1)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0) consider(u + dx, v + dy);
}

}  // namespace ccvfh::describe
