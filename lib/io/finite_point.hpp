#pragma once
// NaN marks a point without depth (a pixel of an organised cloud with no return, or a point cut
// away): every stage skips such points.
#include <cmath>

#include <pcl/point_types.h>

namespace ccvfh::io {

inline bool finitePoint(const pcl::PointXYZRGB& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace ccvfh::io
