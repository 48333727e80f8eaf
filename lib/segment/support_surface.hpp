#pragma once
// The support surface of the organised path: the plane(s) objects stand on, and which pixels are
// left as candidates for objects once they are gone.
#include <vector>

#include "io/cloud_io.hpp"
#include "segment/segmentation.hpp"

namespace ccvfh::segment {

// Fits up to opt.max_planes planes by RANSAC on a 1/16 pixel-grid subsample with a depth-dependent
// inlier band (plane_fit.hpp), clears every full-resolution inlier from `keep`, and then every
// pixel not more than opt.min_height above the first (the support). Returns the planes removed,
// support first; empty when none reached opt.min_plane_inliers.
std::vector<PlaneModel> removeSupport(const io::Cloud& cloud, const SegmentOptions& opt, std::vector<char>& keep);

}  // namespace ccvfh::segment
