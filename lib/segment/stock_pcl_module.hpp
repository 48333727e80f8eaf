#pragma once
// ransac-euclidean, the paper's segmentation on stock PCL (ransac_euclidean.cpp), is built as the
// module libccvfh_segment_pcl.so and loaded when a scene first asks for it, so that ccvfh-segment
// with the default organized method starts without PCL (io/optional_module.hpp).
#include <cstddef>

#include "segment/segmentation.hpp"

namespace ccvfh::segment {

struct StockPclSegmentation {
  // What the loader checks before calling: a module left over from another build is refused.
  std::size_t options_size = 0, result_size = 0;
  Segmentation (*ransac_euclidean)(const io::Cloud& cloud, const SegmentOptions& opt) = nullptr;
};

inline constexpr const char* kStockPclSegmentationModule = "libccvfh_segment_pcl.so";
inline constexpr const char* kStockPclSegmentationEntry = "ccvfh_segment_pcl_module";

// The module's functions, loaded on the first call; throws io::InputError when it cannot be.
const StockPclSegmentation& stockPclSegmentation();

}  // namespace ccvfh::segment
