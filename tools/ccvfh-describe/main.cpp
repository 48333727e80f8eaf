// ccvfh-describe: object point clouds -> descriptor rows (features.csv + features.csv.json),
// and `plot` to draw one object's descriptor with its parts marked (the paper's Figure 2).
#include <spdlog/spdlog.h>

#include "describe/batch.hpp"
#include "describe/plot.hpp"
#include "describe/shards.hpp"
#include "describe_options.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "matched_segments.hpp"
#include "merge_command.hpp"
#include "output_file.hpp"
#include "progress_bar.hpp"
#include "rgbd_input_options.hpp"
#include "tool_runner.hpp"

namespace d = ccvfh::describe;

int main(int argc, char** argv) {
  CLI::App app{"Describe object point clouds with Color-CVFH (or another global descriptor).\n"
               "Example: ccvfh-describe rgbd-dataset/ --output features.csv --jobs 2\n"
               "         ccvfh-describe plot object_000.pcd --output descriptor.png\n"
               "         ccvfh-describe DATASET --shard 0/4 --output part0.csv; ccvfh-describe merge part*.csv --output f.csv",
               "ccvfh-describe"};
  ccvfh::tools::addCommonOptions(app);
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output, plot_input, plot_output;
  std::string label, shard;
  std::vector<std::string> matched;
  d::BatchOptions batch;
  ccvfh::tools::DescriptorFlags flags, plot_flags;
  app.add_option("inputs", inputs, "PCD files, RGB-D colour images, folders of PCDs, segments folders or Washington-layout datasets");
  app.add_option("--output", output, "features CSV (a .json sidecar is written next to it); - for stdout, no sidecar");
  app.add_option("--label", label, "label for inputs that have none of their own");
  app.add_option("--jobs", batch.jobs, "worker threads (output is identical for any value)")->capture_default_str();
  app.add_option("--shard", shard, "I/N: describe only the I-th of N contiguous slices of the input list (0-based); "
                                   "join the parts with `merge`");
  app.add_flag("--strict", batch.strict, "stop (exit 2) at an unusable cloud instead of skipping it");
  app.add_option("--matched", matched, "truth CSVs (ccvfh-dataset label-segments/label-boxes): describe only the "
                                       "segments matched there, labelled with their class");
  ccvfh::tools::addDescriptorOptions(app, flags);
  ccvfh::tools::RgbdInputFlags rgbd;
  ccvfh::tools::addRgbdInputOptions(app, rgbd, false);
  CLI::App* plot = app.add_subcommand("plot", "Draw one object's descriptor as a bar chart with its parts marked");
  plot->fallthrough();  // -v/-q/--version after "plot" go to the main app
  plot->add_option("object", plot_input, "object PCD")->required();
  plot->add_option("--output", plot_output, "PNG to write")->required();
  ccvfh::tools::addDescriptorOptions(*plot, plot_flags);
  ccvfh::tools::MergeFlags merge;
  ccvfh::tools::addMergeCommand(app, merge);

  return ccvfh::tools::runTool(app, argc, argv, [&] {
    if (plot->parsed()) {
      const d::DescribeOptions opt = plot_flags.resolved();
      const auto cloud = ccvfh::io::loadCloud(plot_input);
      std::vector<float> v;
      try { v = d::describeCloud(cloud, opt); }
      catch (const d::UnusableCloud& e) { throw ccvfh::io::InputError(plot_input, e.what(), "plot another object"); }
      d::writePlot(plot_output, d::plotDescriptor(v, d::descriptorParts(opt.descriptor),
                                                  opt.descriptor + ": " + plot_input.filename().string()));
      spdlog::info("wrote {} in {:.2f} s", plot_output.string(), ccvfh::tools::elapsedSeconds());
      return 0;
    }
    if (merge.command->parsed()) return ccvfh::tools::runMerge(merge);
    if (output.empty()) throw ccvfh::io::InputError("--output is required (the features CSV to write)");
    const d::DescribeOptions opt = flags.resolved();
    batch.check();
    batch.load = rgbd.resolved();
    const ccvfh::io::Shard part = shard.empty() ? ccvfh::io::Shard{} : ccvfh::io::parseShard(shard);
    auto items = d::collectInputs(inputs, label);
    if (!matched.empty())
      spdlog::info("--matched: {} unmatched segments left out", ccvfh::tools::keepMatchedSegments(items, matched));
    nlohmann::json extra = {{"tool", "ccvfh-describe"}, {"skipped", nlohmann::json::array()}};
    if (!shard.empty()) {  // even 0/1: a part with its record, so that `merge` takes it
      if (output == "-") throw ccvfh::io::InputError("--shard needs a file --output (a part carries a sidecar)");
      d::ShardSlice slice = d::takeShard(items, part, batch.load);
      items = std::move(slice.items);
      extra["shard"] = std::move(slice.record);
    }
    if (!d::descriptorIsDeterministic(opt.descriptor))
      spdlog::warn("{} (PCL's ESFEstimation) seeds rand() from the clock: rows differ between runs", opt.descriptor);
    ccvfh::tools::ProgressBar bar("describe");
    const d::BatchResult r = d::describeAll(items, opt, batch, bar.callback());
    bar.finish();
    for (const auto& s : r.skipped) spdlog::warn("skipped {}: {}", s.id, s.reason);
    for (const auto& s : r.skipped) extra["skipped"].push_back({{"id", s.id}, {"reason", s.reason}});
    if (output == "-") ccvfh::tools::writeOutput("-", ccvfh::io::featureTableCsv(r.table));  // rows to read, not to train on
    else ccvfh::io::writeFeatureTable(output, r.table, extra);
    if (r.table.rows() == 0) spdlog::warn("no object could be described: {} is empty", output.string());
    spdlog::info("described {} of {} objects ({} skipped) with {} in {:.2f} s", r.table.rows(), items.size(),
                 r.skipped.size(), opt.descriptor, ccvfh::tools::elapsedSeconds());
    return 0;
  });
}
