// The one exported function of libccvfh_segment_pcl.so (stock_pcl_module.hpp says why it exists).
#include "segment/methods.hpp"
#include "segment/stock_pcl_module.hpp"

extern "C" __attribute__((visibility("default"))) const ccvfh::segment::StockPclSegmentation*
ccvfh_segment_pcl_module() {
  using namespace ccvfh::segment;
  static const StockPclSegmentation m{sizeof(SegmentOptions), sizeof(Segmentation), &segmentRansacEuclidean};
  return &m;
}
