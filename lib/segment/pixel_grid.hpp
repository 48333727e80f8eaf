#pragma once
// The pixel grid behind an unorganised depth-camera cloud. Some data sets store a Kinect frame as
// only its valid points, in row order (3 of the 11 mOSD test scenes at hand): the points still lie
// on the camera's pixel rays, so x/z and y/z take values (u - cx)/f and (v - cy)/f for integer
// pixels u, v. Putting them back on that grid lets the organised path (and its neighbour, crease and
// occlusion tests) run on them.
#include <optional>
#include <vector>

#include "io/cloud_io.hpp"

namespace ccvfh::segment {

struct RecoveredGrid {
  io::Cloud cloud;          // organised, NaN where the input has no point
  std::vector<int> source;  // per grid pixel: index into the input cloud, or -1
  float focal = 0;          // pixels, as fitted
};

// Nothing when the cloud is not such a grid: too few points, a focal length outside 100 to 3000 px,
// more than 1 % of the points off the pixel rays by 0.1 px, more than 0.1 % sharing a pixel, or a
// grid larger than 4096 x 4096.
std::optional<RecoveredGrid> recoverPixelGrid(const io::Cloud& cloud);

}  // namespace ccvfh::segment
