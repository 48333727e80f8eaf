// Inverse kinematics per pose: our closed-form UR solver (all solutions) against KDL's numeric
// solvers (one solution per call from a seed), in one process on the same poses. Prints
// microseconds per solve for each, the ratio, and how often KDL converged / found a solution
// that ours also lists.
// Poses: FK of uniformly random joint vectors (fixed seed), so every pose is reachable.
// Usage: ik_bench [--arm ur5] [--poses N] [--repeat N]
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "grasp/kinematics.hpp"
#include "io/math_constants.hpp"

#ifdef CCVFH_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#endif

namespace {
using namespace ccvfh::grasp;
using ccvfh::kPi;
// Thread CPU time rather than wall time: the build machine is shared, and a wall clock would
// charge other processes' time slices to whichever solver happened to be running.
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
};

double seconds(double a, double b) { return b - a; }

// Keeps the optimiser from dropping work whose result is otherwise unused.
volatile double g_sink = 0;

#ifdef CCVFH_HAVE_KDL
KDL::Chain kdlChain(const UrDh& dh) {
  KDL::Chain chain;
  const double a[6] = {0, dh.a2, dh.a3, 0, 0, 0}, d[6] = {dh.d1, 0, 0, dh.d4, dh.d5, dh.d6};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  for (int i = 0; i < 6; ++i)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[i], alpha[i], d[i], 0)));
  return chain;
}

KDL::Frame kdlFrame(const Eigen::Isometry3d& t) {
  KDL::Frame f;
  for (int r = 0; r < 3; ++r) {
    f.p(r) = t.translation()[r];
    for (int c = 0; c < 3; ++c) f.M(r, c) = t.linear()(r, c);
  }
  return f;
}

struct KdlStats {
  double us = 0;
  int converged = 0, among_ours = 0;
};

template <typename Solver>
KdlStats runKdl(Solver& solver, const std::vector<Eigen::Isometry3d>& poses, const std::vector<IkResult>& ours,
                const UrDh& dh) {
  KdlStats s;
  KDL::JntArray seed(6), out(6);
  const Joints home{0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0};
  const auto t0 = Clock::now();
  std::vector<Joints> found(poses.size());
  std::vector<bool> ok(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (int j = 0; j < 6; ++j) seed(j) = home[j];
    ok[i] = solver.CartToJnt(seed, kdlFrame(poses[i]), out) >= 0;
    for (int j = 0; j < 6; ++j) found[i][j] = out(j);
  }
  s.us = seconds(t0, Clock::now()) * 1e6 / poses.size();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseError e = poseError(flangePose(dh, found[i]), poses[i]);
    if (!ok[i] || e.position > 1e-6 || e.rotation > 1e-6) continue;
    ++s.converged;
    for (int k = 0; k < ours[i].count; ++k) {
      double worst = 0;
      for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(wrapToPi(found[i][j] - ours[i].solutions[k].q[j])));
      if (worst < 1e-5) {
        ++s.among_ours;
        break;
      }
    }
  }
  return s;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::string arm = "ur5";
  int n = 10000, repeat = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--arm")) arm = argv[i + 1];
    else if (!std::strcmp(argv[i], "--poses")) n = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
  }
  UrDh dh;
  if (!builtinArm(arm, dh) || n <= 0 || repeat <= 0) {
    std::fprintf(stderr, "usage: ik_bench [--arm ur3|ur5|ur10|ur3e|ur5e|ur10e|ur16e] [--poses N] [--repeat N]\n");
    return 2;
  }
  std::mt19937_64 rng(2013);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<Eigen::Isometry3d> poses(n);
  for (auto& p : poses) {
    Joints q;
    for (double& v : q) v = angle(rng);
    p = flangePose(dh, q);
  }
  Joints lower, upper;
  lower.fill(-2 * kPi);
  upper.fill(2 * kPi);
  const IkOptions options;

  // Closed-form branches only (what the published analytic solvers time), then the full solve:
  // branches + wrapping into limits + FK verification of each + deduplication.
  std::array<Joints, 8> branches;
  std::array<bool, 8> singular;
  const char* reason = "";
  // Each repeat times all poses once; the fastest repeat is reported (least disturbed by the
  // other processes on a shared machine).
  long total_branches = 0;
  double branches_us = 1e300, full_us = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = Clock::now();
    for (const auto& p : poses) total_branches += solveUrBranches(dh, p, 0.0, 1e-9, 1e-10, branches, singular, reason);
    branches_us = std::min(branches_us, seconds(t0, Clock::now()) * 1e6 / n);
  }
  g_sink = g_sink + branches[0][0];

  std::vector<IkResult> ours(n);
  long total_solutions = 0;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = Clock::now();
    for (int i = 0; i < n; ++i) {
      ours[i] = solveIk(dh, lower, upper, poses[i], options);
      total_solutions += ours[i].count;
    }
    full_us = std::min(full_us, seconds(t0, Clock::now()) * 1e6 / n);
  }
  std::printf("arm %s, %d random reachable poses, thread CPU time, fastest of %d repeats\n", arm.c_str(), n, repeat);
  std::printf("ours  closed-form branches          %8.3f us/pose  (%.2f branches per pose)\n", branches_us,
              double(total_branches) / (double(repeat) * n));
  std::printf("ours  full solve (wrap+FK verify)   %8.3f us/pose  (%.2f solutions per pose)\n", full_us,
              double(total_solutions) / (double(repeat) * n));
#ifdef CCVFH_HAVE_KDL
  const KDL::Chain chain = kdlChain(dh);
  KDL::ChainIkSolverPos_LMA lma(chain, 1e-10, 500);
  const int kdl_n = std::min(n, 2000);  // milliseconds each: a subset is enough
  const std::vector<Eigen::Isometry3d> sub(poses.begin(), poses.begin() + kdl_n);
  const std::vector<IkResult> sub_ours(ours.begin(), ours.begin() + kdl_n);
  const KdlStats a = runKdl(lma, sub, sub_ours, dh);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::JntArray qmin(6), qmax(6);
  for (int j = 0; j < 6; ++j) qmin(j) = -2 * kPi, qmax(j) = 2 * kPi;
  KDL::ChainIkSolverPos_NR_JL nr(chain, qmin, qmax, fk, vel, 500, 1e-10);
  const KdlStats b = runKdl(nr, sub, sub_ours, dh);
  std::printf("KDL   ChainIkSolverPos_LMA (1 sol)  %8.3f us/pose  converged %d/%d, %d of them among ours\n", a.us,
              a.converged, kdl_n, a.among_ours);
  std::printf("KDL   ChainIkSolverPos_NR_JL (1 sol)%8.3f us/pose  converged %d/%d, %d of them among ours\n", b.us,
              b.converged, kdl_n, b.among_ours);
  std::printf("ratio KDL LMA / ours full solve      %8.1f x\n", a.us / full_us);
  std::printf("ratio KDL NR_JL / ours full solve    %8.1f x\n", b.us / full_us);
#else
  std::printf("KDL baseline skipped: liborocos-kdl-dev was not found when this was configured\n");
#endif
  return 0;
}
