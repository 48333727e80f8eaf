#include "describe/plot_module.hpp"

#include "io/optional_module.hpp"

namespace ccvfh::describe {

const DescriptorPlotModule& descriptorPlotModule() {
  return io::moduleTable<DescriptorPlotModule>(kDescriptorPlotModule, kDescriptorPlotEntry,
                                               [](const DescriptorPlotModule& m) {
                                                 return m.part_size == sizeof(DescriptorPart) && m.write;
                                               });
}

}  // namespace ccvfh::describe
