#pragma once
// ccvfh-describe's main command (many clouds -> features.csv) and `plot` (one object's
// descriptor as a bar chart): their command-line flags and what each runs.
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "describe/batch.hpp"
#include "describe_options.hpp"
#include "rgbd_input_options.hpp"

namespace ccvfh::tools {

struct DescribeFlags {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output;
  std::string label, shard;
  std::vector<std::string> matched;
  double max_extent = 0;  // --max-extent: 0 describes every segment
  std::vector<std::string> also_output;  // DESCRIPTOR=CSV, parts of --descriptor from the same pass
  int partial_views = 0;
  describe::BatchOptions batch;
  DescriptorFlags descriptor;
  RgbdInputFlags rgbd;
};
void addDescribeOptions(CLI::App& app, DescribeFlags& flags);
int runDescribe(DescribeFlags& flags);

struct PlotFlags {
  std::filesystem::path input, output;
  DescriptorFlags descriptor;
  CLI::App* command = nullptr;
};
void addPlotCommand(CLI::App& app, PlotFlags& flags);
int runPlot(const PlotFlags& flags);

}  // namespace ccvfh::tools
