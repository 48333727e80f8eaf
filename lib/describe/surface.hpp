#pragma once
// The geometry every shape descriptor starts from: the finite points of an object cloud, their
// pixel coordinates when the file had them, and neighbourhood queries over them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"

namespace ccvfh::describe {

// Focal length (pixels) of the Washington RGB-D point-cloud release (../shared/data/real/README.md):
// turns a metric radius into a pixel window at a given depth.
constexpr float kWashingtonFocalPixels = 570.3422f;

struct Surface {
  std::vector<Eigen::Vector3f> points;          // finite points only, in file order
  std::vector<std::int32_t> pixel_x, pixel_y;   // same size as points, or empty
  float focal_pixels = kWashingtonFocalPixels;  // of the camera behind the pixel grid
  bool hasPixels() const { return !pixel_x.empty(); }
};

// Drops non-finite points (NaN points are legal input and never reach a histogram). Keeps pixel
// coordinates unless `use_pixels` is false: the Washington imX/imY, or for an organised cloud
// (height > 1) each point's column and row, with the focal length fitted to the points
// (fitFocalPixels).
Surface finiteSurface(const io::LoadedCloud& cloud, bool use_pixels = true);

// The focal length f of a pinhole camera with u = f x / z + cx and v = f y / z + cy, by least
// squares over the points of `s` (pixel offsets of a crop do not matter: the fit is centred).
// Returns `fallback` when the points do not determine it (one column and one row, or a grid that
// is not a pinhole image: f outside 50..20000 pixels).
float fitFocalPixels(const Surface& s, float fallback);

// Voxel-grid downsampling (one centroid per occupied cube of `leaf` metres, in voxel-index
// order); pixel coordinates are dropped. leaf <= 0 returns the input unchanged.
Surface voxelDownsample(const Surface& s, float leaf);

// Radius neighbourhoods over the points of a Surface for which `active` is non-zero (all when
// `active` is empty). Two strategies:
//  - pixel: the surface's pixel grid (Washington imX/imY, or an organised cloud's columns and
//    rows), f = Surface::focal_pixels. The window of +-ceil(radius * f / z) pixels is sampled
//    with a stride so that at most (2 * kMaxHalfSamples + 1)^2 candidates (plus the 8 adjacent
//    pixels) are tested; the candidates within `radius` in 3D are returned. An approximation
//    made for speed: a subsampled neighbourhood estimates the same covariance. Used for normals
//    only.
//  - grid: a uniform grid of cubes of edge radius / 2 (5 x 5 x 5 cubes cover a query: fewer
//    candidates than 3 x 3 x 3 cubes of edge radius); exact, all neighbours within radius.
class NeighbourSearch {
 public:
  enum class Mode { kGrid, kPixel };
  static constexpr int kMaxHalfSamples = 5;

  NeighbourSearch(const Surface& s, const std::vector<std::uint8_t>& active, float radius, Mode mode);

  // Appends to `out` the active points within `radius` of point i (i itself included when
  // active). Order is deterministic.
  void find(std::size_t i, std::vector<std::uint32_t>& out) const {
    visit(i, [&](std::uint32_t j, const Eigen::Vector3f&) { out.push_back(j); });
  }
  // Calls visit(j, point_j) for the same points in the same order as find(), without building
  // the list: estimateNormals only needs the moments (building and re-reading a list per point
  // cost about 8 % of describing the cereal boxes, by perf sample counts).
  template <typename Visit>
  void visit(std::size_t i, Visit&& visit) const {
    visitUnless(i, [](std::uint32_t) { return false; }, visit);
  }
  // visit() of the points j for which skip(j) is false, in the same order; skip is asked before
  // the distance test, which a caller that would ignore j anyway need not pay for (the smooth
  // regions' growing meets most neighbours after they joined the region).
  template <typename Skip, typename Visit>
  void visitUnless(std::size_t i, Skip&& skip, Visit&& visit) const {
    if (mode_ == Mode::kPixel) visitPixel(i, skip, visit);
    else visitGrid(i, skip, visit);
  }
  Mode mode() const { return mode_; }
  // Pixel mode: whether two active points have one pixel (the first of them is searched).
  bool sharedPixels() const { return shared_pixels_; }

 private:
  template <typename Skip, typename Visit>
  void visitGrid(std::size_t i, Skip& skip, Visit& visit) const;
  template <typename Skip, typename Visit>
  void visitPixel(std::size_t i, Skip& skip, Visit& visit) const;

  const Surface& s_;
  float radius_, radius2_;
  Mode mode_;
  // grid
  Eigen::Vector3f origin_;
  float cell_ = 1.0f;
  int nx_ = 0, ny_ = 0, nz_ = 0, reach_ = 1;
  std::vector<std::uint32_t> cell_start_;   // prefix offsets into sorted_, size cells + 1
  std::vector<std::uint32_t> sorted_;       // active point indices grouped by cell
  // pixel
  int px0_ = 0, py0_ = 0, pw_ = 0, ph_ = 0;
  // The point itself is stored per pixel, not only its index, so the window is read row by row
  // (fetching each candidate from s_.points instead cost about a quarter of describing the
  // fruit clouds, by perf sample counts).
  struct PixelCell {
    Eigen::Vector3f point;
    std::int32_t index = -1;  // -1: empty pixel
  };
  std::vector<PixelCell> image_;
  bool shared_pixels_ = false;
};

// The neighbour strategy for a surface: pixel when it has pixel coordinates and `allow_pixels`.
NeighbourSearch::Mode chooseMode(const Surface& s, bool allow_pixels);

template <typename Skip, typename Visit>
void NeighbourSearch::visitGrid(std::size_t i, Skip& skip, Visit& visit) const {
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
        if (!skip(j) && (s_.points[j] - p).squaredNorm() <= radius2_) visit(j, s_.points[j]);
      }
    }
}

template <typename Skip, typename Visit>
void NeighbourSearch::visitPixel(std::size_t i, Skip& skip, Visit& visit) const {
  const Eigen::Vector3f& p = s_.points[i];
  const int u = s_.pixel_x[i] - px0_, v = s_.pixel_y[i] - py0_;
  if (s_.pixel_x[i] < 0 || s_.pixel_y[i] < 0 || u < 0 || v < 0 || u >= pw_ || v >= ph_) {
    return;  // a point without a pixel has no neighbourhood here (its normal stays undefined)
  }
  const float depth = std::max(p.z(), 1e-3f);
  const int half = std::clamp(static_cast<int>(std::ceil(radius_ * s_.focal_pixels / depth)), 1, 200);
  const int stride = std::max(1, (half + kMaxHalfSamples - 1) / kMaxHalfSamples);
  const int steps = half / stride;
  auto consider = [&](const PixelCell& c) {
    if (c.index >= 0 && !skip(static_cast<std::uint32_t>(c.index)) && (c.point - p).squaredNorm() <= radius2_)
      visit(static_cast<std::uint32_t>(c.index), c.point);
  };
  // The samples inside the image, rows from top to bottom, left to right.
  const int dy0 = std::max(-steps, -(v / stride)), dy1 = std::min(steps, (ph_ - 1 - v) / stride);
  const int dx0 = std::max(-steps, -(u / stride)), dx1 = std::min(steps, (pw_ - 1 - u) / stride);
  for (int dy = dy0; dy <= dy1; ++dy) {
    const PixelCell* row = image_.data() + static_cast<std::size_t>(v + dy * stride) * pw_ + u;
    for (int dx = dx0; dx <= dx1; ++dx) consider(row[dx * stride]);
  }
  // The strided samples alone reach only the pixels congruent to (u, v) modulo the stride: a
  // region grown over them would split into stride^2 interleaved lattices. The 8 adjacent
  // pixels join the lattices.
  if (stride > 1)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx != 0 || dy != 0) && u + dx >= 0 && u + dx < pw_ && v + dy >= 0 && v + dy < ph_)
          consider(image_[static_cast<std::size_t>(v + dy) * pw_ + (u + dx)]);
}

}  // namespace ccvfh::describe
