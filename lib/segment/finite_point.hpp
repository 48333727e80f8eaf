#pragma once
// NaN marks a pixel without depth in an organised cloud; every organised-path step skips it.
#include <cmath>

#include <pcl/point_types.h>

namespace ccvfh::segment {

inline bool finitePoint(const pcl::PointXYZRGB& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace ccvfh::segment
