#pragma once
// The smallest eigenvalue of a symmetric 3x3 matrix and its eigenvector, for the normals (the
// normal is the eigenvector of the neighbourhood covariance's smallest eigenvalue).
#include <Eigen/Core>

namespace ccvfh::describe {

struct Eigenpair {
  double value = 0.0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  // unit length
};

// What Eigen::SelfAdjointEigenSolver<Matrix3d>::computeDirect(m) gives as eigenvalues()(0) and
// eigenvectors().col(0), bit for bit: the solver's own root and kernel steps in its order, without
// the steps that only make the other two eigenvectors (the middle one always, the largest one
// when the smallest eigenvalue is the most distinct). Reads the lower triangle of m, as the
// solver does.
Eigenpair smallestEigenpair(const Eigen::Matrix3d& m);

}  // namespace ccvfh::describe
