#include "describe/normals.hpp"

#include <cmath>
#include <limits>

#include "describe/smallest_eigenpair.hpp"

namespace ccvfh::describe {
namespace {

// GCC's and Clang's generic vectors: element-wise IEEE arithmetic, one SSE2 register on x86-64.
using Double2 = double __attribute__((vector_size(16)));

}  // namespace

SurfaceNormals estimateNormals(const Surface& s, const std::vector<std::uint8_t>& active, float radius,
                               NeighbourSearch::Mode mode, const SurfaceNormals* all) {
  const std::size_t n = s.points.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SurfaceNormals out;
  out.normal.assign(n, Eigen::Vector3f::Constant(nan));
  out.curvature.assign(n, nan);
  const NeighbourSearch search(s, active, radius, mode);
  const bool pixels = search.mode() == NeighbourSearch::Mode::kPixel && !search.sharedPixels();
  if (pixels && active.empty()) {
    out.pixel_radius = radius;
    out.neighbours.assign(n, 0);
  }
  // The active points' windows sample the same pixels as every point's, in the same order, and
  // with no pixel shared each pixel holds the same point or none: a window holding as many
  // neighbours as in `all` holds the same ones, and the eigen solver need not run again. CVFH's
  // smooth regions re-estimate the normals of their points (Aldoma 2011): 17 k of the 38 k
  // smooth points of Washington table_1_32's objects have only smooth neighbours.
  const bool reuse = all && pixels && all->pixel_radius == radius && all->neighbours.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active.empty() && !active[i]) continue;
    // Moments about the query point in double: no cancellation for clouds far from the origin.
    const Eigen::Vector3d p0 = s.points[i].cast<double>();
    // The six distinct second moments: d_a * d_b == d_b * d_a exactly, so the lower triangle
    // copied from the upper one is the same matrix, bit for bit, as summing all nine. Each sum
    // is a lane of a two-double vector (SSE2, baseline x86-64): a lane adds the same terms in the
    // same order as a scalar would. Left to scalars, GCC packed sx and sy itself, through two
    // 8-byte stores and a 16-byte reload that waited on them, and spilled two more sums to the
    // stack: that stall held about 40 % of estimateNormals' perf samples.
    const Double2 p01 = {p0.x(), p0.y()};
    const double pz = p0.z();
    Double2 s01 = {0, 0}, xx_xy = {0, 0}, xz_yz = {0, 0}, yy_zz = {0, 0};
    double sz = 0;
    std::size_t count = 0;
    search.visit(i, [&](std::uint32_t, const Eigen::Vector3f& q) {
      const Double2 d01 = Double2{q.x(), q.y()} - p01;
      const double dz = static_cast<double>(q.z()) - pz;
      const Double2 dx = {d01[0], d01[0]}, dzz = {dz, dz}, dyz = {d01[1], dz};
      s01 += d01;
      sz += dz;
      xx_xy += dx * d01;
      xz_yz += d01 * dzz;
      yy_zz += dyz * dyz;
      ++count;
    });
    const double sx = s01[0], sy = s01[1], xx = xx_xy[0], xy = xx_xy[1], xz = xz_yz[0], yz = xz_yz[1],
                 yy = yy_zz[0], zz = yy_zz[1];
    if (!out.neighbours.empty()) out.neighbours[i] = static_cast<std::uint32_t>(count);
    if (count < 3) continue;
    if (reuse && count == all->neighbours[i]) {
      out.normal[i] = all->normal[i];
      out.curvature[i] = all->curvature[i];
      continue;
    }
    Eigen::Matrix3d sq;
    sq << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    const double k = static_cast<double>(count);
    const Eigen::Vector3d mean = Eigen::Vector3d(sx, sy, sz) / k;
    const Eigen::Matrix3d cov = sq / k - mean * mean.transpose();
    const Eigenpair smallest = smallestEigenpair(cov);
    const double trace = cov.trace();
    Eigen::Vector3d normal = smallest.vector;
    if (!normal.allFinite() || !(trace > 0.0)) continue;
    if (normal.dot(-p0) < 0.0) normal = -normal;  // towards the camera at the origin
    out.normal[i] = normal.normalized().cast<float>();
    out.curvature[i] = static_cast<float>(std::max(0.0, smallest.value) / trace);
  }
  return out;
}

}  // namespace ccvfh::describe
