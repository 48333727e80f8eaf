#include "describe/principal_extents.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

namespace ccvfh::describe {
namespace {

// The value of rank k (0 = smallest): an order statistic, so the result is one of the values
// and does not depend on how ties are ordered.
double rank(std::vector<double>& v, std::size_t k) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

std::array<float, kExtentBins> principalExtents(const Surface& s) {
  if (s.points.empty()) throw std::invalid_argument("principalExtents: no point");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : s.points) mean += p.cast<double>();
  mean /= static_cast<double>(s.points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : s.points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(s.points.size());
  // Eigenvalues come in increasing order.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  std::array<float, kExtentBins> out{};
  std::vector<double> proj(s.points.size());
  // Ranks k and n - 1 - k: the same pair whichever sign the eigenvector has.
  const std::size_t k = static_cast<std::size_t>(kExtentTrim * static_cast<double>(proj.size() - 1));
  for (std::size_t a = 0; a < kExtentBins; ++a) {
    const Eigen::Vector3d axis = eig.eigenvectors().col(static_cast<Eigen::Index>(kExtentBins - 1 - a));
    for (std::size_t i = 0; i < s.points.size(); ++i) proj[i] = axis.dot(s.points[i].cast<double>() - mean);
    const double lo = rank(proj, k);
    const double hi = rank(proj, proj.size() - 1 - k);
    out[a] = static_cast<float>(hi - lo);
  }
  return out;
}

}  // namespace ccvfh::describe
