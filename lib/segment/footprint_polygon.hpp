#pragma once
// Convex outlines of point sets in a support plane's 2D frame (the table's extent, an object's
// footprint), through Boost.Geometry. Boost's headers only: OpenCV's imgproc did this before and
// brought libopencv_core with 14 more libraries (X11, GLX, LAPACK, TBB) into ccvfh-segment's
// start-up, 7 of the 10 ms of `ccvfh-segment --version`.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace ccvfh::segment {

// The convex hull, counter-clockwise in (x, y), without the closing repeat of the first vertex;
// empty for no points, the two ends for collinear ones.
std::vector<Eigen::Vector2f> convexHull(const std::vector<Eigen::Vector2f>& points);

// Douglas-Peucker simplification of a closed polygon: every dropped vertex lies within
// `tolerance` of the result. Returns the polygon itself when fewer than 3 vertices would remain.
std::vector<Eigen::Vector2f> simplifyPolygon(const std::vector<Eigen::Vector2f>& polygon, double tolerance);

// How many of the points lie inside the polygon or on its boundary (0 for fewer than 3 vertices).
std::size_t countCovered(const std::vector<Eigen::Vector2f>& points, const std::vector<Eigen::Vector2f>& polygon);

}  // namespace ccvfh::segment
