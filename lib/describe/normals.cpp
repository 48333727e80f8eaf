#include "describe/normals.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace ccvfh::describe {

SurfaceNormals estimateNormals(const Surface& s, const std::vector<std::uint8_t>& active, float radius,
                               NeighbourSearch::Mode mode) {
  const std::size_t n = s.points.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SurfaceNormals out;
  out.normal.assign(n, Eigen::Vector3f::Constant(nan));
  out.curvature.assign(n, nan);
  const NeighbourSearch search(s, active, radius, mode);
  for (std::size_t i = 0; i < n; ++i) {
    if (!active.empty() && !active[i]) continue;
    // Moments about the query point in double: no cancellation for clouds far from the origin.
    const Eigen::Vector3d p0 = s.points[i].cast<double>();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    // The six distinct second moments: d_a * d_b == d_b * d_a exactly, so the lower triangle
    // copied from the upper one is the same matrix, bit for bit, as summing all nine.
    double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    std::size_t count = 0;
    search.visit(i, [&](std::uint32_t, const Eigen::Vector3f& q) {
      const Eigen::Vector3d d = q.cast<double>() - p0;
      sum += d;
      xx += d.x() * d.x(); xy += d.x() * d.y(); xz += d.x() * d.z();
      yy += d.y() * d.y(); yz += d.y() * d.z(); zz += d.z() * d.z();
      ++count;
    });
    if (count < 3) continue;
    Eigen::Matrix3d sq;
    sq << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    const double k = static_cast<double>(count);
    const Eigen::Vector3d mean = sum / k;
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
