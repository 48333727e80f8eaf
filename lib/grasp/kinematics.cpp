#include "grasp/kinematics.hpp"

#include <cmath>

#include "io/input_error.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::grasp {
namespace {

constexpr double kTwoPi = 2 * kPi;

}  // namespace

// Link transform A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha) with alpha in {0, pi/2, -pi/2} given by
// its sine (0, 1, -1), so that cos(pi/2) is exactly 0 rather than 6e-17.
Eigen::Isometry3d linkTransform(double theta, double d, double a, int sin_alpha) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double ca = sin_alpha == 0 ? 1.0 : 0.0, sa = static_cast<double>(sin_alpha);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << c, -s * ca, s * sa,
                s, c * ca, -c * sa,
                0, sa, ca;
  t.translation() << a * c, a * s, d;
  return t;
}

namespace {

inline double a2Reach(const UrDh& dh, double c2, double c23) { return dh.a2 * c2 + dh.a3 * c23; }

// Into (-pi, pi] for |a| < 3 pi, which is all the solver produces; cheaper than remainder().
inline double wrapSmall(double a) {
  if (a > kPi) a -= kTwoPi;
  else if (a <= -kPi) a += kTwoPi;
  if (a > kPi) a -= kTwoPi;
  else if (a <= -kPi) a += kTwoPi;
  return a;
}

// Shifts q by whole turns into [lo, hi], to the representative nearest `ref`. False when no
// whole-turn shift of q lies inside.
bool wrapIntoLimits(double q, double lo, double hi, double ref, double& out) {
  const double kmin = std::ceil((lo - q) / kTwoPi), kmax = std::floor((hi - q) / kTwoPi);
  if (kmin > kmax) return false;
  double k = std::round((ref - q) / kTwoPi);
  k = std::min(std::max(k, kmin), kmax);
  out = q + k * kTwoPi;
  // Rounding in q + k*2pi may step just outside a limit that q itself touched.
  out = std::min(std::max(out, lo), hi);
  return true;
}

}  // namespace

const std::vector<std::string>& builtinArmNames() {
  static const std::vector<std::string> names{"ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e"};
  return names;
}

// Source: Universal Robots, "DH Parameters for calculations of kinematics and dynamics"
// (universal-robots.com/articles/ur/application-installation/dh-parameters-for-calculations-of-
// kinematics-and-dynamics/), CB3 rows for ur3/ur5/ur10 and e-Series rows for ur3e..ur16e.
bool builtinArm(const std::string& name, UrDh& out) {
  //                                 d1        a2        a3        d4        d5       d6
  if (name == "ur3")   { out = UrDh{0.1519,   -0.24365, -0.21325, 0.11235,  0.08535, 0.0819};  return true; }
  if (name == "ur5")   { out = UrDh{0.089159, -0.425,   -0.39225, 0.10915,  0.09465, 0.0823};  return true; }
  if (name == "ur10")  { out = UrDh{0.1273,   -0.612,   -0.5723,  0.163941, 0.1157,  0.0922};  return true; }
  if (name == "ur3e")  { out = UrDh{0.15185,  -0.24355, -0.2132,  0.13105,  0.08535, 0.0921};  return true; }
  if (name == "ur5e")  { out = UrDh{0.1625,   -0.425,   -0.3922,  0.1333,   0.0997,  0.0996};  return true; }
  if (name == "ur10e") { out = UrDh{0.1807,   -0.6127,  -0.57155, 0.17415,  0.11985, 0.11655}; return true; }
  if (name == "ur16e") { out = UrDh{0.1807,   -0.4784,  -0.36,    0.17415,  0.11985, 0.11655}; return true; }
  return false;
}

// The product A1..A6 written out for this structure (see the frames in solveUrBranches): joints
// 2-4 turn about the common axis z1, so only q1, q2, q2+q3, q2+q3+q4, q5 and q6 need sines and
// cosines. Equal to the DH product to rounding; tested against KDL's chain FK.
Eigen::Isometry3d flangePoseByDhProduct(const UrDh& dh, const Joints& q) {
  return linkTransform(q[0], dh.d1, 0, 1) * linkTransform(q[1], 0, dh.a2, 0) * linkTransform(q[2], 0, dh.a3, 0) *
         linkTransform(q[3], dh.d4, 0, 1) * linkTransform(q[4], dh.d5, 0, -1) * linkTransform(q[5], dh.d6, 0, 0);
}

Eigen::Isometry3d flangePose(const UrDh& dh, const Joints& q) {
  double s1, c1, s2, c2, s23, c23, s234, c234, s5, c5, s6, c6;
  sincos(q[0], &s1, &c1);
  sincos(q[1], &s2, &c2);
  sincos(q[1] + q[2], &s23, &c23);
  sincos(q[1] + q[2] + q[3], &s234, &c234);
  sincos(q[4], &s5, &c5);
  sincos(q[5], &s6, &c6);
  const Eigen::Vector3d x1(c1, s1, 0), y1(0, 0, 1), z1(s1, -c1, 0);
  const Eigen::Vector3d x4 = c234 * x1 + s234 * y1, z4 = s234 * x1 - c234 * y1;  // y4 = z1
  const Eigen::Vector3d x5 = c5 * x4 + s5 * z1, z5 = -s5 * x4 + c5 * z1;       // y5 = -z4
  Eigen::Isometry3d t;
  t.linear().col(0) = c6 * x5 - s6 * z4;
  t.linear().col(1) = -s6 * x5 - c6 * z4;
  t.linear().col(2) = z5;
  t.translation() = (a2Reach(dh, c2, c23)) * x1 + Eigen::Vector3d(0, 0, dh.d1 + dh.a2 * s2 + dh.a3 * s23) +
                    dh.d4 * z1 + dh.d5 * z4 + dh.d6 * z5;
  t.makeAffine();
  return t;
}

bool elbowUp(const UrDh& dh, const Joints& q) {
  const double reach = dh.a2 * std::cos(q[1]) + dh.a3 * std::cos(q[1] + q[2]);
  return -dh.a2 * dh.a3 * std::sin(q[2]) * reach > 0;
}

PoseError poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  PoseError e;
  e.position = (a.translation() - b.translation()).norm();
  e.rotation = (a.linear() - b.linear()).norm() / std::sqrt(2.0);
  return e;
}

double wrapToPi(double a) {
  if (!std::isfinite(a)) return a;
  a = std::remainder(a, kTwoPi);  // [-pi, pi]
  return a <= -kPi ? a + kTwoPi : a;
}

void IkOptions::check() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throw io::InputError(std::string(name) + " must be a finite number > 0");
  };
  positive(wrist_singular_tolerance, "IK wrist singular tolerance");
  positive(position_tolerance, "IK position tolerance");
  positive(rotation_tolerance, "IK rotation tolerance");
  positive(duplicate_tolerance, "IK duplicate tolerance");
  positive(reach_tolerance, "IK reach tolerance");
  for (double r : reference)
    if (!std::isfinite(r)) throw io::InputError("IK reference joints must be finite");
}

// Closed-form IK of the UR structure, derived from the geometry (the structure is the one
// analysed by K. P. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
// Arms", Georgia Tech, 2013; this derivation and code are our own). Notation: base frame 0,
// DH frames 1..6, z_i the axis of joint i+1, T = base -> flange with columns x6, y6, z6, p.
//
//  q1: z1 = (sin q1, -cos q1, 0) is the common axis of joints 2, 3, 4. Along z1 the chain only
//      moves by d4 (d5 and d6 are perpendicular to it or along z6), so the origin of frame 5,
//      P5 = p - d6 z6, satisfies P5 . z1 = d4. With P5 = r (cos phi, sin phi):
//      r sin(q1 - phi) = d4  =>  q1 = phi + asin(d4/r)  or  phi + pi - asin(d4/r).
//      r < |d4|: the wrist is inside the cylinder around the base axis: unreachable. r = |d4|:
//      the two shoulder branches meet (shoulder singularity), reported once.
//  q5: joints 2-4 rotate about z1 and so do not change z6 . z1, which works out to cos q5.
//      q5 = +-acos(z6 . z1).
//  q6: z1 expressed in frame 6 is (cos q6 sin q5, -sin q6 sin q5, cos q5), hence
//      q6 = atan2(-(y6 . z1) / sin q5, (x6 . z1) / sin q5). sin q5 = 0 (wrist singularity: z6 is
//      parallel to z1, joints 4 and 6 coaxial) leaves q6 free: it takes the reference value and
//      q4 absorbs the rest.
//  q2, q3, q4: with q5, q6 known, R_4^6 gives z4 = -sin q6 x6 - cos q6 y6 and
//      x4 = cos q5 cos q6 x6 - cos q5 sin q6 y6 - sin q5 z6. The origin of frame 3 (joint 4) is
//      O3 = P5 - d5 z4 - d4 z1. In the vertical plane of the arm (frame 1: x1 = (cos q1,
//      sin q1, 0), y1 = up, origin (0, 0, d1)) O3 = (X, Y) is reached by the planar 2R chain
//      a2, a3: X + iY = e^{i q2} (a2 + a3 e^{i q3}), so cos q3 = (X^2 + Y^2 - a2^2 - a3^2) /
//      (2 a2 a3) (elbow up/down: +-acos) and q2 = atan2(Y, X) - atan2(a3 sin q3, a2 + a3 cos q3).
//      q2 + q3 + q4 is the angle of x4 in that plane: q4 = atan2(x4 . y1, x4 . x1) - q2 - q3.
int solveUrBranches(const UrDh& dh, const Eigen::Isometry3d& flange, double reference_q6,
                    double wrist_singular_tolerance, double reach_tolerance,
                    std::array<Joints, 8>& out, std::array<bool, 8>& wrist_singular, const char*& reason) {
  reason = "";
  const Eigen::Matrix3d& R = flange.linear();
  const Eigen::Vector3d x6 = R.col(0), y6 = R.col(1), z6 = R.col(2);
  const Eigen::Vector3d p5 = flange.translation() - dh.d6 * z6;
  if (!p5.allFinite() || !R.allFinite()) {
    reason = "the pose is not finite";
    return 0;
  }
  const double r = std::sqrt(p5.x() * p5.x() + p5.y() * p5.y());
  // Each shoulder branch as (q1, sin q1, cos q1): the sines and cosines follow from the geometry
  // (angle sums), which spares the trigonometric calls a second time.
  double q1s[2], s1s[2], c1s[2];
  if (r < 1e-12) {
    if (std::abs(dh.d4) > 1e-12) {
      reason = "the wrist centre lies on the base axis (unreachable with the shoulder offset d4)";
      return 0;
    }
    // d4 = 0 and the wrist on the base axis: q1 is free; 0 and pi by convention.
    q1s[0] = 0, s1s[0] = 0, c1s[0] = 1;
    q1s[1] = kPi, s1s[1] = 0, c1s[1] = -1;
  } else {
    double ratio = dh.d4 / r;
    if (std::abs(ratio) > 1 + reach_tolerance) {
      reason = "the wrist centre is closer to the base axis than the shoulder offset d4";
      return 0;
    }
    ratio = std::min(1.0, std::max(-1.0, ratio));
    const double sp = p5.y() / r, cp = p5.x() / r, sa = ratio, ca = std::sqrt(1 - ratio * ratio);
    // q1 = phi + alpha and q1 = phi + pi - alpha, with sin alpha = d4 / r, cos alpha >= 0.
    s1s[0] = sp * ca + cp * sa, c1s[0] = cp * ca - sp * sa;
    s1s[1] = -(sp * ca - cp * sa), c1s[1] = -(cp * ca + sp * sa);
    q1s[0] = std::atan2(s1s[0], c1s[0]);
    q1s[1] = std::atan2(s1s[1], c1s[1]);
  }
  const double ref6 = wrapToPi(reference_q6);
  double rs6, rc6;
  sincos(ref6, &rs6, &rc6);
  const double a2a3 = 2 * dh.a2 * dh.a3, a_sq = dh.a2 * dh.a2 + dh.a3 * dh.a3;
  int n = 0;
  bool any_planar = false;
  bool too_far = false;
  for (int b1 = 0; b1 < 2; ++b1) {
    const double q1 = q1s[b1], s1 = s1s[b1], c1 = c1s[b1];
    const Eigen::Vector3d z1(s1, -c1, 0);
    const double c5 = std::min(1.0, std::max(-1.0, z6.dot(z1)));
    const double q5a = std::acos(c5), s5a = std::sqrt(std::max(0.0, 1 - c5 * c5));
    const double zn = x6.dot(z1), zo = y6.dot(z1);
    for (int b5 = 0; b5 < 2; ++b5) {
      const double q5 = b5 == 0 ? q5a : -q5a, s5 = b5 == 0 ? s5a : -s5a;
      const bool singular = s5a < wrist_singular_tolerance;
      double q6 = ref6, s6 = rs6, c6 = rc6;
      if (!singular) {
        // cos q6 sin q5 = x6 . z1 and -sin q6 sin q5 = y6 . z1
        const double cc = zn / s5, ss = -zo / s5, h = std::sqrt(cc * cc + ss * ss);
        c6 = cc / h, s6 = ss / h;
        q6 = std::atan2(s6, c6);
      }
      const Eigen::Vector3d z4 = -s6 * x6 - c6 * y6;
      const Eigen::Vector3d x4 = c5 * c6 * x6 - c5 * s6 * y6 - s5 * z6;
      const Eigen::Vector3d o3 = p5 - dh.d5 * z4 - dh.d4 * z1;
      const double X = o3.x() * c1 + o3.y() * s1, Y = o3.z() - dh.d1;
      const double q234 = std::atan2(x4.z(), x4.x() * c1 + x4.y() * s1);
      double c3 = (X * X + Y * Y - a_sq) / a2a3;
      if (std::abs(c3) > 1 + reach_tolerance) {
        too_far = too_far || c3 * (a2a3 > 0 ? 1 : -1) > 0;
        continue;
      }
      any_planar = true;
      c3 = std::min(1.0, std::max(-1.0, c3));
      const double q3a = std::acos(c3), s3a = std::sqrt(std::max(0.0, 1 - c3 * c3));
      const double k1 = dh.a2 + dh.a3 * c3;
      for (int b3 = 0; b3 < 2; ++b3) {
        const double q3 = b3 == 0 ? q3a : -q3a, k2 = dh.a3 * (b3 == 0 ? s3a : -s3a);
        // q2 = atan2(Y, X) - atan2(k2, k1) as one atan2 of the angle difference.
        const double q2 = std::atan2(Y * k1 - X * k2, X * k1 + Y * k2);
        out[n] = Joints{q1, q2, q3, wrapSmall(q234 - q2 - q3), q5, q6};
        wrist_singular[n] = singular;
        ++n;
      }
    }
  }
  if (!any_planar)
    reason = too_far ? "the pose is out of reach (beyond the stretched arm)"
                     : "the pose is out of reach (too close to the shoulder for the folded arm)";
  return n;
}

IkResult solveIk(const UrDh& dh, const Joints& lower, const Joints& upper, const Eigen::Isometry3d& flange,
                 const IkOptions& options) {
  IkResult result;
  std::array<Joints, 8> branches;
  std::array<bool, 8> singular;
  result.analytic = solveUrBranches(dh, flange, options.reference[5], options.wrist_singular_tolerance,
                                    options.reach_tolerance, branches, singular, result.reason);
  for (int b = 0; b < result.analytic; ++b) {
    IkSolution s;
    bool inside = true;
    for (int j = 0; j < 6 && inside; ++j)
      inside = wrapIntoLimits(branches[b][j], lower[j], upper[j], options.reference[j], s.q[j]);
    if (!inside) {
      ++result.dropped_by_limits;
      continue;
    }
    s.error = poseError(flangePose(dh, s.q), flange);
    if (!(s.error.position <= options.position_tolerance) || !(s.error.rotation <= options.rotation_tolerance)) {
      ++result.dropped_by_fk;
      continue;
    }
    bool duplicate = false;
    for (int k = 0; k < result.count && !duplicate; ++k) {
      double worst = 0;
      for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(result.solutions[k].q[j] - s.q[j]));
      duplicate = worst <= options.duplicate_tolerance;
    }
    if (duplicate) {
      ++result.duplicates;
      continue;
    }
    s.elbow_up = elbowUp(dh, s.q);
    s.wrist_singular = singular[b];
    result.solutions[result.count++] = s;
  }
  if (result.count == 0 && result.analytic > 0)
    result.reason = result.dropped_by_limits > 0 ? "every solution is outside the joint limits"
                                                 : "no solution reproduces the pose (numerical failure)";
  return result;
}

}  // namespace ccvfh::grasp
