#pragma once
// Fast support-plane fit for the organised path: RANSAC on a pixel-grid subsample, then
// least-squares refinement on the inliers. The tutorial pipeline scores every hypothesis on every
// point; on a 640x480 frame a 1/16 subsample finds the same dominant plane in a fraction of the time.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"
#include "io/kinect_noise.hpp"

namespace ccvfh::segment {

struct PlaneFitOptions {
  float distance = 0.02f;     // minimum inlier band (metres)
  float noise_sigmas = 3.0f;  // band = max(distance, noise_sigmas * io::kinectAxialSigma(z))
  int iterations = 200;
  std::size_t min_inliers = 300;  // on the candidate points given
  std::uint64_t seed = 0;
};

// Inlier band half-width at depth z. Inline: the support's removal asks for it at every pixel.
inline float planeBand(const PlaneFitOptions& opt, float z) {
  return std::max(opt.distance, opt.noise_sigmas * io::kinectAxialSigma(z));
}

// Fits a plane to cloud[candidates]. Coefficients (a, b, c, d) with a unit normal oriented
// towards the camera (d > 0). `inliers` receives the candidate indices inside the band. Returns
// nothing when no hypothesis reaches min_inliers.
std::optional<Eigen::Vector4f> fitPlane(const io::Cloud& cloud, const std::vector<int>& candidates,
                                        const PlaneFitOptions& opt, std::vector<int>* inliers);

// Least-squares plane through cloud[indices] (smallest eigenvector of the covariance), oriented
// towards the camera. Needs at least 3 non-collinear points.
std::optional<Eigen::Vector4f> leastSquaresPlane(const io::Cloud& cloud, const std::vector<int>& indices);

}  // namespace ccvfh::segment
