#include "describe/stock_pcl_module.hpp"

#include "io/optional_module.hpp"

namespace ccvfh::describe {

const StockPclDescriptors& stockPclDescriptors() {
  return io::moduleTable<StockPclDescriptors>(
      kStockPclDescriptorsModule, kStockPclDescriptorsEntry, [](const StockPclDescriptors& m) {
        return m.surface_size == sizeof(Surface) && m.options_size == sizeof(CvfhOptions) &&
               m.cloud_size == sizeof(io::LoadedCloud) && m.cvfh && m.vfh && m.our_cvfh && m.esf && m.gasd_color;
      });
}

}  // namespace ccvfh::describe
