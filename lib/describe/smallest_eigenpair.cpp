#include "describe/smallest_eigenpair.hpp"

#include <utility>

#include <Eigen/Eigenvalues>

namespace ccvfh::describe {

Eigenpair smallestEigenpair(const Eigen::Matrix3d& mat) {
  // Eigen 3.4's direct_selfadjoint_eigenvalues<..., 3, false>::run, step for step; computeRoots
  // and extract_kernel are the solver's own functions, so their arithmetic is the same code.
  using Solver = Eigen::internal::direct_selfadjoint_eigenvalues<Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>, 3, false>;
  const double shift = mat.trace() / 3.0;
  Eigen::Matrix3d scaled = mat.template selfadjointView<Eigen::Lower>();
  scaled.diagonal().array() -= shift;
  const double scale = scaled.cwiseAbs().maxCoeff();
  if (scale > 0) scaled /= scale;
  Eigen::Vector3d roots;
  Solver::computeRoots(scaled, roots);
  Eigenpair out;
  out.value = roots(0) * scale + shift;
  if ((roots(2) - roots(0)) <= Eigen::NumTraits<double>::epsilon()) {
    out.vector = Eigen::Vector3d::UnitX();  // the three eigenvalues are the same: the solver's identity
    return out;
  }
  // The eigenvector of the most distinct eigenvalue (k) first, then that of the other end (l).
  double d0 = roots(2) - roots(1);
  const double d1 = roots(1) - roots(0);
  int k = 0, l = 2;
  if (d0 > d1) {
    std::swap(k, l);
    d0 = d1;
  }
  Eigen::Matrix3d tmp = scaled;
  tmp.diagonal().array() -= roots(k);
  Eigen::Vector3d first, representative;
  Solver::extract_kernel(tmp, first, representative);
  if (k == 0) {
    out.vector = first;
    return out;
  }
  if (d0 <= 2 * Eigen::NumTraits<double>::epsilon() * d1) {
    out.vector = representative;
    out.vector -= first.dot(out.vector) * out.vector;
    out.vector.normalize();
  } else {
    tmp = scaled;
    tmp.diagonal().array() -= roots(l);
    Eigen::Vector3d dummy;
    Solver::extract_kernel(tmp, out.vector, dummy);
  }
  return out;
}

}  // namespace ccvfh::describe
