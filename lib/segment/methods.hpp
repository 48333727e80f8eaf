#pragma once
// The two segmentation methods behind segmentScene (segmentation.cpp dispatches).
#include "segment/segmentation.hpp"

namespace ccvfh::segment {

// The seed paper's section II.A on stock PCL: ROI, RANSAC plane(s), Euclidean clustering. Built into
// libccvfh_segment_pcl.so: call it through stockPclSegmentation() (stock_pcl_module.hpp).
Segmentation segmentRansacEuclidean(const io::Cloud& cloud, const SegmentOptions& opt);

// Organised fast path on the pixel grid (cloud.isOrganized() must hold).
Segmentation segmentOrganized(const io::Cloud& cloud, const SegmentOptions& opt, const SceneWork& work = {});

// True when p is finite and inside the ROI box.
// Without short-circuits: it runs on every pixel, and a frame's holes make branches unpredictable.
inline bool inRoi(const pcl::PointXYZRGB& p, const SegmentOptions& opt) {
  return std::isfinite(p.x) & std::isfinite(p.y) & std::isfinite(p.z) & (p.x >= opt.roi_min[0]) &
         (p.x <= opt.roi_max[0]) & (p.y >= opt.roi_min[1]) & (p.y <= opt.roi_max[1]) &
         (p.z >= opt.roi_min[2]) & (p.z <= opt.roi_max[2]);
}

}  // namespace ccvfh::segment
