// ccvfh-describe: object point clouds -> descriptor rows (features.csv + features.csv.json),
// `plot` to draw one object's descriptor with its parts marked (the paper's Figure 2), and
// `merge` to join the parts of a --shard I/N run.
#include "describe_command.hpp"
#include "merge_command.hpp"
#include "tool_runner.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Describe object point clouds with Color-CVFH (or another global descriptor).\n"
               "Example: ccvfh-describe rgbd-dataset/ --output features.csv --jobs 2\n"
               "         ccvfh-describe plot object_000.pcd --output descriptor.png\n"
               "         ccvfh-describe DATASET --shard 0/4 --output part0.csv; ccvfh-describe merge part*.csv --output f.csv",
               "ccvfh-describe"};
  ccvfh::tools::addCommonOptions(app);
  ccvfh::tools::DescribeFlags describe;
  ccvfh::tools::addDescribeOptions(app, describe);
  ccvfh::tools::PlotFlags plot;
  ccvfh::tools::addPlotCommand(app, plot);
  ccvfh::tools::MergeFlags merge;
  ccvfh::tools::addMergeCommand(app, merge);
  return ccvfh::tools::runTool(app, argc, argv, [&] {
    if (plot.command->parsed()) return ccvfh::tools::runPlot(plot);
    if (merge.command->parsed()) return ccvfh::tools::runMerge(merge);
    return ccvfh::tools::runDescribe(describe);
  });
}
