#include "segment/stock_pcl_module.hpp"

#include "io/optional_module.hpp"

namespace ccvfh::segment {

const StockPclSegmentation& stockPclSegmentation() {
  return io::moduleTable<StockPclSegmentation>(
      kStockPclSegmentationModule, kStockPclSegmentationEntry, [](const StockPclSegmentation& m) {
        return m.options_size == sizeof(SegmentOptions) && m.result_size == sizeof(Segmentation) && m.ransac_euclidean;
      });
}

}  // namespace ccvfh::segment
