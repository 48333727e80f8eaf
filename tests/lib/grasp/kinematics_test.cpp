// Forward and inverse kinematics of the UR family: round trips over random joint vectors,
// singular and unreachable poses, joint-limit wrapping, and FK against KDL (the library version).
#include "grasp/kinematics.hpp"
#include "io/math_constants.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#ifdef CCVFH_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#endif

namespace ccvfh::grasp {
namespace {


Joints fullTurnLimit(double v) { return Joints{v, v, v, v, v, v}; }

// Distance (rad) of q from the singular configurations: wrist (sin q5 = 0), elbow (sin q3 = 0)
// and shoulder (the wrist centre on the cylinder of radius d4 around the base axis, where the
// asin of the q1 derivation has its branch point).
double singularDistance(const UrDh& dh, const Joints& q) {
  const Eigen::Isometry3d t = flangePose(dh, q);
  const Eigen::Vector3d p5 = t.translation() - dh.d6 * t.linear().col(2);
  const double ratio = std::min(1.0, std::abs(dh.d4) / std::hypot(p5.x(), p5.y()));
  return std::min({std::abs(std::sin(q[4])), std::abs(std::sin(q[2])), kPi / 2 - std::asin(ratio)});
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, EverySolutionReproducesThePoseAndQIsAmongThem) {
  UrDh dh;
  ASSERT_TRUE(builtinArm(GetParam(), dh));
  std::mt19937_64 rng(20130101);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const Joints lower = fullTurnLimit(-2 * kPi), upper = fullTurnLimit(2 * kPi);
  IkOptions options;
  int near_singular = 0, total_solutions = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    Joints q;
    for (double& v : q) v = angle(rng);
    const Eigen::Isometry3d pose = flangePose(dh, q);
    const IkResult ik = solveIk(dh, lower, upper, pose, options);
    ASSERT_GT(ik.count, 0) << "trial " << trial << ": " << ik.reason;
    const bool near = singularDistance(dh, q) < 1e-3;
    near_singular += near;
    const double tol = near ? 1e-6 : 1e-9;
    double best = 1e9;
    for (int i = 0; i < ik.count; ++i) {
      const IkSolution& s = ik.solutions[i];
      const PoseError e = poseError(flangePose(dh, s.q), pose);
      EXPECT_LE(e.position, tol) << "trial " << trial << " solution " << i;
      EXPECT_LE(e.rotation, tol) << "trial " << trial << " solution " << i;
      double worst = 0;
      for (int j = 0; j < 6; ++j) {
        ASSERT_TRUE(std::isfinite(s.q[j]));
        EXPECT_GE(s.q[j], lower[j]);
        EXPECT_LE(s.q[j], upper[j]);
        worst = std::max(worst, std::abs(wrapToPi(s.q[j] - q[j])));
      }
      best = std::min(best, worst);
    }
    total_solutions += ik.count;
    EXPECT_LE(best, 1e-6) << "trial " << trial << ": q is not among the " << ik.count << " solutions";
    if (::testing::Test::HasFailure()) break;  // one failing trial is enough to read
  }
  // Generic poses of this structure have 8 solutions; some random poses lose a shoulder branch
  // to the reach limit, so the mean lies a little below.
  EXPECT_GT(total_solutions, 6 * 10000);
  RecordProperty("near_singular", near_singular);
}

INSTANTIATE_TEST_SUITE_P(BuiltinArms, RoundTrip, ::testing::ValuesIn(builtinArmNames()),
                         [](const auto& info) { return info.param; });

TEST(Kinematics, Ur5DhIsThePublishedTable) {
  UrDh dh;
  ASSERT_TRUE(builtinArm("ur5", dh));
  EXPECT_EQ(dh.d1, 0.089159);
  EXPECT_EQ(dh.a2, -0.425);
  EXPECT_EQ(dh.a3, -0.39225);
  EXPECT_EQ(dh.d4, 0.10915);
  EXPECT_EQ(dh.d5, 0.09465);
  EXPECT_EQ(dh.d6, 0.0823);
  EXPECT_FALSE(builtinArm("ur6", dh));
}

TEST(Kinematics, FastForwardKinematicsEqualsTheDhProduct) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi);
  for (const std::string& name : builtinArmNames()) {
    UrDh dh;
    ASSERT_TRUE(builtinArm(name, dh));
    for (int trial = 0; trial < 1000; ++trial) {
      Joints q;
      for (double& v : q) v = angle(rng);
      const PoseError e = poseError(flangePose(dh, q), flangePoseByDhProduct(dh, q));
      ASSERT_LE(e.position, 1e-14) << name;
      ASSERT_LE(e.rotation, 1e-14) << name;
    }
  }
}

TEST(Kinematics, ZeroPoseMatchesTheDhGeometry) {
  // At q = 0 the UR arm lies stretched along -x of the base: x = a2 + a3, y = -(d4 + d6),
  // z = d1 - d5 (the flange points along -y).
  UrDh dh;
  const Eigen::Isometry3d t = flangePose(dh, Joints{});
  EXPECT_NEAR(t.translation().x(), dh.a2 + dh.a3, 1e-15);
  EXPECT_NEAR(t.translation().y(), -(dh.d4 + dh.d6), 1e-15);
  EXPECT_NEAR(t.translation().z(), dh.d1 - dh.d5, 1e-15);
  EXPECT_NEAR(t.linear().col(2).y(), -1.0, 1e-15);
}

TEST(Kinematics, WristSingularityTakesReferenceQ6AndStillReproducesThePose) {
  UrDh dh;
  const Joints q{0.3, -1.2, 1.1, -0.4, 0.0, 0.7};  // q5 = 0: joints 4 and 6 coaxial
  const Eigen::Isometry3d pose = flangePose(dh, q);
  IkOptions options;
  options.reference[5] = 0.25;
  const IkResult ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), pose, options);
  ASSERT_GT(ik.count, 0) << ik.reason;
  int singular = 0;
  for (int i = 0; i < ik.count; ++i) {
    const IkSolution& s = ik.solutions[i];
    const PoseError e = poseError(flangePose(dh, s.q), pose);
    EXPECT_LE(e.position, 1e-9);
    EXPECT_LE(e.rotation, 1e-9);
    if (s.wrist_singular) {
      ++singular;
      EXPECT_DOUBLE_EQ(s.q[5], 0.25);
      EXPECT_NEAR(std::abs(std::sin(s.q[4])), 0.0, 1e-9);
    }
  }
  EXPECT_GT(singular, 0);
  // q5 = +0 and -0 are one solution: the duplicates are merged.
  EXPECT_GT(ik.duplicates, 0);
}

TEST(Kinematics, ElbowSingularityStretchedArmMergesTheElbowBranches) {
  UrDh dh;
  const Joints q{0.5, -0.7, 0.0, 0.4, 1.0, 0.2};  // q3 = 0: upper arm and forearm aligned
  const Eigen::Isometry3d pose = flangePose(dh, q);
  const IkResult ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), pose, IkOptions{});
  ASSERT_GT(ik.count, 0) << ik.reason;
  bool found = false;
  for (int i = 0; i < ik.count; ++i) {
    const PoseError e = poseError(flangePose(dh, ik.solutions[i].q), pose);
    EXPECT_LE(e.position, 1e-6);
    EXPECT_LE(e.rotation, 1e-6);
    double worst = 0;
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(wrapToPi(ik.solutions[i].q[j] - q[j])));
    found = found || worst < 1e-6;
  }
  EXPECT_TRUE(found);
  EXPECT_LT(ik.count, 8);
}

TEST(Kinematics, ShoulderSingularityGivesOneShoulderBranch) {
  // Place the wrist centre exactly on the cylinder of radius d4 around the base axis.
  UrDh dh;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();  // z6 down
  pose.translation() = Eigen::Vector3d(dh.d4, 0.0, 0.2);  // P5 = p + d6 * up: r = d4
  const IkResult ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), pose, IkOptions{});
  ASSERT_GT(ik.count, 0) << ik.reason;
  for (int i = 0; i < ik.count; ++i) {
    const PoseError e = poseError(flangePose(dh, ik.solutions[i].q), pose);
    EXPECT_LE(e.position, 1e-9);
    EXPECT_LE(e.rotation, 1e-9);
  }
  EXPECT_LE(ik.count, 4);  // the two shoulder branches coincide
}

TEST(Kinematics, UnreachablePosesReportAReasonAndNoNaN) {
  UrDh dh;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.2);
  IkResult ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), far, IkOptions{});
  EXPECT_EQ(ik.count, 0);
  EXPECT_NE(std::string(ik.reason).find("out of reach"), std::string::npos) << ik.reason;

  Eigen::Isometry3d axis = Eigen::Isometry3d::Identity();  // z6 up, wrist centre on the base axis
  axis.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 + dh.d6);
  ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), axis, IkOptions{});
  EXPECT_EQ(ik.count, 0);
  EXPECT_NE(std::string(ik.reason).find("base axis"), std::string::npos) << ik.reason;

  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), nan, IkOptions{});
  EXPECT_EQ(ik.count, 0);
  EXPECT_STRNE(ik.reason, "");
}

TEST(Kinematics, SolutionsAreWrappedIntoLimitsNearTheReference) {
  UrDh dh;
  const Joints q{2.5, -1.0, 1.5, -2.0, 1.2, -2.8};
  const Eigen::Isometry3d pose = flangePose(dh, q);
  IkOptions options;
  options.reference = Joints{6.0, 0, 0, 0, 0, -6.0};
  const IkResult wide = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), pose, options);
  ASSERT_GT(wide.count, 0);
  for (int i = 0; i < wide.count; ++i) {
    EXPECT_GT(wide.solutions[i].q[0], 0.0);  // the whole-turn copy nearest 6.0
    EXPECT_LT(wide.solutions[i].q[5], 0.0);
  }
  // Limits of +-pi/2 on joint 1 drop the branches whose shoulder points elsewhere.
  Joints lower = fullTurnLimit(-2 * kPi), upper = fullTurnLimit(2 * kPi);
  lower[0] = -kPi / 2;
  upper[0] = kPi / 2;
  const IkResult narrow = solveIk(dh, lower, upper, pose, IkOptions{});
  EXPECT_GT(narrow.dropped_by_limits, 0);
  for (int i = 0; i < narrow.count; ++i) {
    EXPECT_GE(narrow.solutions[i].q[0], -kPi / 2);
    EXPECT_LE(narrow.solutions[i].q[0], kPi / 2);
  }
}

TEST(Kinematics, ElbowUpMatchesTheGeometricPicture) {
  UrDh dh;
  // UR home-like pose: upper arm vertical, forearm horizontal: the elbow is the highest point.
  EXPECT_TRUE(elbowUp(dh, Joints{0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0}));
  // Upper arm horizontal, forearm hanging up from it to a wrist above: the elbow is below the
  // shoulder-wrist line.
  EXPECT_FALSE(elbowUp(dh, Joints{0, 0, -kPi / 2, -kPi / 2, -kPi / 2, 0}));
  // Mirror the elbow: same wrist position, elbow below the shoulder-wrist line.
  const Joints up{0.2, -1.9, 1.4, -1.0, -1.57, 0.3};
  const IkResult ik = solveIk(dh, fullTurnLimit(-2 * kPi), fullTurnLimit(2 * kPi), flangePose(dh, up), IkOptions{});
  int ups = 0;
  for (int i = 0; i < ik.count; ++i) ups += ik.solutions[i].elbow_up;
  EXPECT_EQ(ups * 2, ik.count);  // each (shoulder, wrist) branch has one elbow-up, one elbow-down
}

#ifdef CCVFH_HAVE_KDL
TEST(Kinematics, ForwardKinematicsMatchesKdl) {
  for (const std::string& name : builtinArmNames()) {
    UrDh dh;
    ASSERT_TRUE(builtinArm(name, dh));
    KDL::Chain chain;
    const double a[6] = {0, dh.a2, dh.a3, 0, 0, 0}, d[6] = {dh.d1, 0, 0, dh.d4, dh.d5, dh.d6};
    const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
    for (int i = 0; i < 6; ++i)
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[i], alpha[i], d[i], 0)));
    KDL::ChainFkSolverPos_recursive fk(chain);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int trial = 0; trial < 200; ++trial) {
      Joints q;
      KDL::JntArray jq(6);
      for (int j = 0; j < 6; ++j) jq(j) = q[j] = angle(rng);
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(jq, f), 0);
      const Eigen::Isometry3d t = flangePose(dh, q);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(t.translation()[r], f.p[r], 1e-12) << name;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(t.linear()(r, c), f.M(r, c), 1e-12) << name;
      }
    }
  }
}
#endif

}  // namespace
}  // namespace ccvfh::grasp
