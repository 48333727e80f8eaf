#include "describe/normals.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace ccvfh::describe {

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
    // copied from the upper one is the same matrix, bit for bit, as summing all nine. Every
    // sum is a scalar of its own, not an Eigen::Vector3d: GCC packed two of the vector's three
    // into one SSE register through the stack, and the reload stalled on the two stores behind
    // it (a third of estimateNormals' perf samples). The additions are the same, in the same order.
    double sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    const double px = p0.x(), py = p0.y(), pz = p0.z();
    std::size_t count = 0;
    search.visit(i, [&](std::uint32_t, const Eigen::Vector3f& q) {
      const double dx = static_cast<double>(q.x()) - px, dy = static_cast<double>(q.y()) - py,
                   dz = static_cast<double>(q.z()) - pz;
      sx += dx; sy += dy; sz += dz;
      xx += dx * dx; xy += dx * dy; xz += dx * dz;
      yy += dy * dy; yz += dy * dz; zz += dz * dz;
      ++count;
    });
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
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
    const double trace = cov.trace();
    Eigen::Vector3d normal = eig.eigenvectors().col(0);
    if (!normal.allFinite() || !(trace > 0.0)) continue;
    if (normal.dot(-p0) < 0.0) normal = -normal;  // towards the camera at the origin
    out.normal[i] = normal.normalized().cast<float>();
    out.curvature[i] = static_cast<float>(std::max(0.0, lambda(0)) / trace);
  }
  return out;
}

}  // namespace ccvfh::describe
