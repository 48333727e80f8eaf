#pragma once
// Surface normals and curvature by principal component analysis of a radius neighbourhood
// (Rusu 2009, "Semantic 3D object maps", section 4.3; the method of pcl::NormalEstimation):
// the normal is the eigenvector of the smallest eigenvalue of the neighbourhood covariance,
// curvature = lambda_min / (lambda_0 + lambda_1 + lambda_2), oriented towards the viewpoint
// (the camera origin). Tested against pcl::NormalEstimation.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "describe/surface.hpp"

namespace ccvfh::describe {

struct SurfaceNormals {
  std::vector<Eigen::Vector3f> normal;  // per Surface point; NaN when fewer than 3 neighbours
  std::vector<float> curvature;         // per Surface point; NaN likewise
  bool finite(std::size_t i) const { return std::isfinite(curvature[i]); }
  // Set by estimateNormals over every point of a surface by pixel windows in which no two points
  // share a pixel: the radius, and per point the neighbours its estimate summed. Then a point
  // whose window among a subset of the points holds as many has the same neighbours in the same
  // order (see estimateNormals), and so the same normal, bit for bit. 0 and empty otherwise.
  float pixel_radius = 0.0f;
  std::vector<std::uint32_t> neighbours;
};

// Normals of the points where `active` is non-zero (all when empty), from active neighbours
// only; inactive points get NaN. `all` (optional) are normals of the same surface from every
// point: those that the active neighbours are sure to reproduce are copied, not estimated again.
// Pure function: safe to call from many threads at once.
SurfaceNormals estimateNormals(const Surface& s, const std::vector<std::uint8_t>& active, float radius,
                               NeighbourSearch::Mode mode, const SurfaceNormals* all = nullptr);

}  // namespace ccvfh::describe
