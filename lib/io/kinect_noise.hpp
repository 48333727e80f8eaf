#pragma once
// Axial (depth) noise of a Kinect v1 / PrimeSense sensor: one model for the sensor that ccvfh-synth
// simulates (lib/synth/kinect_model.cpp) and the thresholds that the organised segmentation grows
// with depth (lib/segment), so that what the generator adds is what the segmentation allows for.
// C. V. Nguyen, S. Izadi, D. Lovell, "Modeling Kinect Sensor Noise for Improved 3D Reconstruction
// and Tracking", 3DIMPVT 2012, eq. (6), in metres, z in metres, theta the incidence angle:
//   sigma_z(z, theta) = 0.0012 + 0.0019 (z - 0.4)^2 + 0.0001 / sqrt(z) * theta^2 / (pi/2 - theta)^2
#include <algorithm>
#include <cmath>

#include "io/math_constants.hpp"

namespace ccvfh::io {

// For a surface facing the sensor (theta = 0). T is float in the segmentation, double in the
// generator; the arithmetic is the same in both.
template <typename T>
T kinectAxialSigma(T z) {
  const T d = z - T(0.4);
  return T(0.0012) + T(0.0019) * d * d;
}

// At incidence angle theta (rad), clamped just below grazing where the term diverges.
inline double kinectAxialSigma(double z, double theta) {
  theta = std::min(theta, kPi / 2 - 0.05);
  const double g = theta / (kPi / 2 - theta);
  return kinectAxialSigma(z) + 0.0001 / std::sqrt(z) * g * g;
}

}  // namespace ccvfh::io
