#pragma once
// `ccvfh-describe plot` draws with OpenCV, which brings some 15 libraries (X11, GLX, LAPACK, TBB)
// to every start of the tool: about 16 ms of a 26 ms start-up. The plot is built as the module
// libccvfh_describe_plot.so (plot.hpp) and loaded only by that subcommand (io/optional_module.hpp).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "describe/descriptor.hpp"

namespace ccvfh::describe {

struct DescriptorPlotModule {
  std::size_t part_size = 0;  // what the loader checks: a module of another build is refused
  // plotDescriptor, written as a PNG (atomically).
  void (*write)(const std::filesystem::path& png, const std::vector<float>& values,
                const std::vector<DescriptorPart>& parts, const std::string& title) = nullptr;
};

inline constexpr const char* kDescriptorPlotModule = "libccvfh_describe_plot.so";
inline constexpr const char* kDescriptorPlotEntry = "ccvfh_describe_plot_module";

// The module's table, loaded on the first call; throws io::InputError when it cannot be.
const DescriptorPlotModule& descriptorPlotModule();

}  // namespace ccvfh::describe
