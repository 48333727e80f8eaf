#include "describe/principal_extents.hpp"

#include <algorithm>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace ccvfh::describe {
namespace {

// The six faces of a box of the given edges, sampled every `step`, turned by `turn` and moved
// to `at`: what a capture from all sides would hold.
Surface boxSurface(const Eigen::Vector3f& edges, float step, const Eigen::Matrix3f& turn,
                   const Eigen::Vector3f& at) {
  Surface s;
  const Eigen::Vector3f h = edges / 2;
  for (float x = -h.x(); x <= h.x() + 1e-6f; x += step)
    for (float y = -h.y(); y <= h.y() + 1e-6f; y += step)
      for (float z = -h.z(); z <= h.z() + 1e-6f; z += step) {
        const bool face = std::abs(std::abs(x) - h.x()) < step / 2 || std::abs(std::abs(y) - h.y()) < step / 2 ||
                          std::abs(std::abs(z) - h.z()) < step / 2;
        if (face) s.points.push_back(turn * Eigen::Vector3f(x, y, z) + at);
      }
  return s;
}

const Eigen::Matrix3f kTurn =
    (Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX())).toRotationMatrix();

TEST(PrincipalExtents, ABoxGivesItsEdgesLongestFirstWhateverItsPose) {
  const Surface s = boxSurface({0.05f, 0.2f, 0.1f}, 0.002f, kTurn, {0.1f, -0.2f, 0.9f});
  const auto e = principalExtents(s);
  // The trim drops 1 % of the points at each end, a little of each edge.
  EXPECT_NEAR(e[0], 0.2f, 0.2f * 0.03f);
  EXPECT_NEAR(e[1], 0.1f, 0.1f * 0.04f);
  EXPECT_NEAR(e[2], 0.05f, 0.05f * 0.06f);
  EXPECT_LE(e[2], e[1]);
  EXPECT_LE(e[1], e[0]);
}

TEST(PrincipalExtents, ScaleWithTheObject) {
  // Two bottles of one family that differ by 4 % (docs/scenes.md): the histograms cannot tell
  // them apart, the extents must.
  const Surface a = boxSurface({0.066f, 0.06f, 0.205f}, 0.002f, kTurn, {0, 0, 1});
  Surface b = a;
  for (auto& p : b.points) p = (p - Eigen::Vector3f(0, 0, 1)) * 1.04f + Eigen::Vector3f(0, 0, 1);
  const auto ea = principalExtents(a), eb = principalExtents(b);
  for (std::size_t i = 0; i < kExtentBins; ++i) EXPECT_NEAR(eb[i], ea[i] * 1.04f, ea[i] * 1e-4f) << i;
}

TEST(PrincipalExtents, AFewStrayPointsDoNotSetThem) {
  Surface s = boxSurface({0.05f, 0.2f, 0.1f}, 0.002f, kTurn, {0, 0, 1});
  const auto clean = principalExtents(s);
  std::mt19937_64 rng(3);
  // Flying pixels and a leaking mask put points up to 15 cm off the object, not metres.
  std::uniform_real_distribution<float> off(-0.15f, 0.15f);
  const std::size_t stray = s.points.size() / 200;  // 0.5 %: fewer than the trim at either end
  for (std::size_t i = 0; i < stray; ++i) s.points.emplace_back(off(rng), off(rng), 1 + off(rng));
  const auto e = principalExtents(s);
  for (std::size_t i = 0; i < kExtentBins; ++i) EXPECT_NEAR(e[i], clean[i], clean[i] * 0.05f) << i;
  EXPECT_LT(e[2], 0.06f);  // not the 30 cm the stray points span
}

TEST(PrincipalExtents, PointOrderDoesNotMatter) {
  Surface s = boxSurface({0.05f, 0.2f, 0.1f}, 0.003f, kTurn, {0, 0, 1});
  const auto e = principalExtents(s);
  std::reverse(s.points.begin(), s.points.end());
  const auto r = principalExtents(s);
  for (std::size_t i = 0; i < kExtentBins; ++i) EXPECT_NEAR(r[i], e[i], 1e-6f) << i;
}

TEST(PrincipalExtents, OnePointIsZeroAndNoPointIsAnError) {
  Surface s;
  EXPECT_THROW(principalExtents(s), std::invalid_argument);
  s.points.emplace_back(0.1f, 0.2f, 0.9f);
  const auto e = principalExtents(s);
  for (float x : e) EXPECT_EQ(x, 0.0f);
}

}  // namespace
}  // namespace ccvfh::describe
