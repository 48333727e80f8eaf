#pragma once
// The geometry every shape descriptor starts from: the finite points of an object cloud, their
// pixel coordinates when the file had them, and neighbourhood queries over them.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"

namespace ccvfh::describe {

struct Surface {
  std::vector<Eigen::Vector3f> points;          // finite points only, in file order
  std::vector<std::int32_t> pixel_x, pixel_y;   // same size as points, or empty
  bool hasPixels() const { return !pixel_x.empty(); }
};

// Drops non-finite points (NaN points are legal input and never reach a histogram). Keeps the
// Washington imX/imY pixel coordinates unless `use_pixels` is false.
Surface finiteSurface(const io::LoadedCloud& cloud, bool use_pixels = true);

// Voxel-grid downsampling (one centroid per occupied cube of `leaf` metres, in voxel-index
// order); pixel coordinates are dropped. leaf <= 0 returns the input unchanged.
Surface voxelDownsample(const Surface& s, float leaf);

// Focal length (pixels) of the Washington RGB-D point-cloud release (../shared/data/real/README.md):
// turns a metric radius into a pixel window at a given depth.
constexpr float kWashingtonFocalPixels = 570.3422f;

// Radius neighbourhoods over the points of a Surface for which `active` is non-zero (all when
// `active` is empty). Two strategies:
//  - pixel: the Washington pixel grid. The window of +-ceil(radius * f / z) pixels is sampled
//    with a stride so that at most (2 * kMaxHalfSamples + 1)^2 candidates (plus the 8
//    adjacent pixels) are tested; the candidates within `radius` in 3D are returned. An approximation made for speed: a
//    subsampled neighbourhood estimates the same covariance. Used for normals only.
//  - grid: a uniform grid of cubes of edge radius / 2 (5 x 5 x 5 cubes cover a query: fewer
//    candidates than 3 x 3 x 3 cubes of edge radius); exact, all neighbours within radius.
class NeighbourSearch {
 public:
  enum class Mode { kGrid, kPixel };
  static constexpr int kMaxHalfSamples = 5;

  NeighbourSearch(const Surface& s, const std::vector<std::uint8_t>& active, float radius, Mode mode);

  // Appends to `out` the active points within `radius` of point i (i itself included when
  // active). Order is deterministic.
  void find(std::size_t i, std::vector<std::uint32_t>& out) const;
  Mode mode() const { return mode_; }

 private:
  void findGrid(std::size_t i, std::vector<std::uint32_t>& out) const;
  void findPixel(std::size_t i, std::vector<std::uint32_t>& out) const;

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
  // The point itself is stored per pixel, not only its index: the window is read row by row,
  // and fetching each candidate from s_.points was most of the time spent in normals.
  struct PixelCell {
    Eigen::Vector3f point;
    std::int32_t index = -1;  // -1: empty pixel
  };
  std::vector<PixelCell> image_;
};

// The neighbour strategy for a surface: pixel when it has pixel coordinates and `allow_pixels`.
NeighbourSearch::Mode chooseMode(const Surface& s, bool allow_pixels);

}  // namespace ccvfh::describe
