// The one exported function of libccvfh_describe_plot.so (plot_module.hpp says why it exists).
#include "describe/plot.hpp"
#include "describe/plot_module.hpp"

namespace {
void writeDescriptorPlot(const std::filesystem::path& png, const std::vector<float>& values,
                         const std::vector<ccvfh::describe::DescriptorPart>& parts, const std::string& title) {
  ccvfh::describe::writePlot(png, ccvfh::describe::plotDescriptor(values, parts, title));
}
}  // namespace

extern "C" __attribute__((visibility("default"))) const ccvfh::describe::DescriptorPlotModule*
ccvfh_describe_plot_module() {
  static const ccvfh::describe::DescriptorPlotModule m{sizeof(ccvfh::describe::DescriptorPart), &writeDescriptorPlot};
  return &m;
}
