#include "segment/plane_fit.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "io/kinect_noise.hpp"

namespace ccvfh::segment {
namespace {

Eigen::Vector3f pos(const io::Cloud& cloud, int i) { return cloud[i].getVector3fMap(); }

Eigen::Vector4f orientTowardsCamera(const Eigen::Vector3f& n, const Eigen::Vector3f& on_plane) {
  Eigen::Vector4f c;
  c.head<3>() = n;
  c[3] = -n.dot(on_plane);
  // The camera sits at the origin: d > 0 means the normal points to its side.
  if (c[3] < 0) c = -c;
  return c;
}

bool inBand(const Eigen::Vector4f& c, const Eigen::Vector3f& p, const PlaneFitOptions& opt) {
  return std::abs(c.head<3>().dot(p) + c[3]) <= planeBand(opt, p.z());
}

}  // namespace

std::optional<Eigen::Vector4f> leastSquaresPlane(const io::Cloud& cloud, const std::vector<int>& indices) {
  if (indices.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : indices) mean += pos(cloud, i).cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = pos(cloud, i).cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success || es.eigenvalues()[1] <= 0) return std::nullopt;
  const Eigen::Vector3f n = es.eigenvectors().col(0).cast<float>().normalized();
  return orientTowardsCamera(n, mean.cast<float>());
}

std::optional<Eigen::Vector4f> fitPlane(const io::Cloud& cloud, const std::vector<int>& candidates,
                                        const PlaneFitOptions& opt, std::vector<int>* inliers) {
  if (candidates.size() < 3) return std::nullopt;
  std::mt19937_64 rng(opt.seed);
  // Hypotheses are scored on a fixed random subset; only the winner is scored on everything.
  std::vector<int> scoring = candidates;
  std::shuffle(scoring.begin(), scoring.end(), rng);
  const std::size_t score_n = std::min<std::size_t>(scoring.size(), 3000);
  scoring.resize(score_n);
  // The scoring points' coordinates and bands, gathered once, one array per coordinate: every
  // hypothesis tests the same 3000, and the compiler vectorises the test over such arrays.
  std::vector<float> sx(score_n), sy(score_n), sz(score_n), score_band(score_n);
  for (std::size_t k = 0; k < score_n; ++k) {
    const Eigen::Vector3f p = pos(cloud, scoring[k]);
    sx[k] = p.x(); sy[k] = p.y(); sz[k] = p.z();
    score_band[k] = planeBand(opt, p.z());
  }
  std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);

  Eigen::Vector4f best = Eigen::Vector4f::Zero();
  std::size_t best_score = 0;
  for (int it = 0; it < opt.iterations; ++it) {
    const Eigen::Vector3f a = pos(cloud, candidates[pick(rng)]);
    const Eigen::Vector3f b = pos(cloud, candidates[pick(rng)]);
    const Eigen::Vector3f c = pos(cloud, candidates[pick(rng)]);
    const Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    if (!(len > 1e-9f)) continue;  // degenerate (collinear or repeated) sample
    const Eigen::Vector4f h = orientTowardsCamera(n / len, a);
    // Summed as Eigen's dot() sums three terms, so that the counts are those of h.head<3>().dot(p).
    const float h0 = h[0], h1 = h[1], h2 = h[2], h3 = h[3];
    int score_in = 0;
    for (std::size_t k = 0; k < score_n; ++k)
      score_in += std::abs((h0 * sx[k] + (h1 * sy[k] + h2 * sz[k])) + h3) <= score_band[k];
    const std::size_t score = static_cast<std::size_t>(score_in);
    if (score > best_score) { best_score = score; best = h; }
  }
  if (best_score < 3) return std::nullopt;

  // Least-squares refinement: the RANSAC winner passes through 3 noisy points; the refit
  // through all its inliers is what thresholds are applied to.
  std::vector<int> in;
  for (int round = 0; round < 3; ++round) {
    in.clear();
    for (int i : candidates)
      if (inBand(best, pos(cloud, i), opt)) in.push_back(i);
    if (round == 2) break;
    const auto refined = leastSquaresPlane(cloud, in);
    if (!refined) break;
    best = *refined;
  }
  if (in.size() < opt.min_inliers) return std::nullopt;
  if (inliers) *inliers = std::move(in);
  return best;
}

}  // namespace ccvfh::segment
