#include "describe/smallest_eigenpair.hpp"

#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace ccvfh::describe {
namespace {

void expectSameAsTheSolver(const Eigen::Matrix3d& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m);
  const Eigenpair p = smallestEigenpair(m);
  EXPECT_EQ(p.value, eig.eigenvalues()(0)) << m;
  EXPECT_EQ(p.vector, eig.eigenvectors().col(0)) << m;
}

TEST(SmallestEigenpair, IsTheDirectSolversBitForBit) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int t = 0; t < 20000; ++t) {
    // Covariances of flat, elongated and round point sets, as normal estimation meets them, in
    // metres squared: both orders of the most distinct eigenvalue, and near-equal pairs.
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i) = g(rng);
    const Eigen::Vector3d spread(std::pow(10.0, -2 - 4 * std::uniform_real_distribution<double>(0, 1)(rng)),
                                 t % 3 == 0 ? 1e-4 : 2e-4 * (1 + g(rng) * g(rng)), 1e-4 * (1 + (t % 5)));
    const Eigen::Matrix3d m = a * spread.asDiagonal() * a.transpose() * 1e-2;
    expectSameAsTheSolver(m);
  }
  // Degenerate ones: all eigenvalues equal, two equal, zero, and only the lower triangle set.
  expectSameAsTheSolver(Eigen::Matrix3d::Identity());
  expectSameAsTheSolver(Eigen::Matrix3d::Zero());
  expectSameAsTheSolver(Eigen::Vector3d(1, 1, 2).asDiagonal());
  expectSameAsTheSolver(Eigen::Vector3d(1, 2, 2).asDiagonal());
  Eigen::Matrix3d lower = Eigen::Matrix3d::Zero();
  lower << 2, 9, 9, 0.5, 1, 9, 0.25, 0.125, 3;
  expectSameAsTheSolver(lower);
}

}  // namespace
}  // namespace ccvfh::describe
