#pragma once
// The descriptor of one object as a bar chart with its parts marked, after the seed paper's
// Figure 2 ("the structure of Color-CVFH").
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "describe/descriptor.hpp"

namespace ccvfh::describe {

// One bar per bin, parts shaded alternately and labelled under the axis. Each part is scaled
// to its own maximum (parts sum to 100 each, but a hue peak would flatten everything else).
cv::Mat plotDescriptor(const std::vector<float>& values, const std::vector<DescriptorPart>& parts,
                       const std::string& title);

// Writes the PNG atomically (io::writePng).
void writePlot(const std::filesystem::path& png, const cv::Mat& image);

}  // namespace ccvfh::describe
