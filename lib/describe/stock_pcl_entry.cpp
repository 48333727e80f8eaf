// The one exported function of libccvfh_describe_pcl.so (stock_pcl_module.hpp says why it exists).
#include "describe/stock_pcl_module.hpp"

extern "C" __attribute__((visibility("default"))) const ccvfh::describe::StockPclDescriptors*
ccvfh_describe_pcl_module() {
  using namespace ccvfh::describe;
  static const StockPclDescriptors m{sizeof(Surface), sizeof(CvfhOptions), sizeof(ccvfh::io::LoadedCloud),
                                     &pcl_stock::cvfh, &pcl_stock::vfh, &pcl_stock::ourCvfh, &pcl_stock::esf,
                                     &pcl_stock::gasdColor};
  return &m;
}
