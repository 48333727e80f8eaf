#include "describe_command.hpp"

#include <spdlog/spdlog.h>

#include "describe/partial_views.hpp"
#include "describe/plot_module.hpp"
#include "describe/shards.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "matched_segments.hpp"
#include "size_gate.hpp"
#include "output_file.hpp"
#include "progress_bar.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {
namespace d = describe;

void addDescribeOptions(CLI::App& app, DescribeFlags& f) {
  app.add_option("inputs", f.inputs, "PCD files, RGB-D colour images, Washington crops (_crop.png) or masked frames, folders of them, segments folders or Washington-layout datasets");
  app.add_option("--output", f.output, "features CSV (a .json sidecar is written next to it); - for stdout, no sidecar");
  app.add_option("--label", f.label, "label for inputs that have none of their own");
  app.add_option("--jobs", f.batch.jobs, "worker threads (output is identical for any value)")->capture_default_str();
  app.add_option("--shard", f.shard, "I/N: describe only the I-th of N contiguous slices of the input list (0-based); "
                                     "join the parts with `merge`");
  app.add_flag("--strict", f.batch.strict, "stop (exit 2) at an unusable cloud instead of skipping it");
  app.add_option("--matched", f.matched, "truth CSVs (ccvfh-dataset label-segments/label-boxes): describe only the "
                                         "segments matched there, labelled with their class");
  app.add_option("--max-extent", f.max_extent, "metres: leave out segments whose box has a longer side (larger than "
                                               "any object to be known: blinds, walls); 0 describes all")
      ->capture_default_str();
  app.add_option("--partial-views", f.partial_views, "K: also describe K partial views of every input (a side or "
                                                     "the lower part cut away, as a neighbour hides it), rows "
                                                     "<id>#view<k>; for training sets")->capture_default_str();
  app.add_option("--also-output", f.also_output, "DESCRIPTOR=CSV: also write the features of DESCRIPTOR, a part "
                                                 "of --descriptor (cvfh or color-hist of color-cvfh), from the same "
                                                 "pass; the same file as a run with --descriptor DESCRIPTOR")
      ->allow_extra_args(false);
  addDescriptorOptions(app, f.descriptor);
  addRgbdInputOptions(app, f.rgbd, false);
}

namespace {

struct PartOutput {
  std::string descriptor;
  std::filesystem::path csv;
};

// --also-output DESCRIPTOR=CSV; with --cvfh-impl pcl, "cvfh" is the stock variant as --descriptor is.
// Whether DESCRIPTOR is a part of --descriptor, describeAllWithParts checks before any cloud is read.
std::vector<PartOutput> partOutputs(const std::vector<std::string>& specs, const d::DescribeOptions& opt,
                                    const std::filesystem::path& output) {
  std::vector<PartOutput> parts;
  if (!specs.empty() && output == "-")
    throw io::InputError("--also-output needs a file --output, not - (each part carries a sidecar)");
  for (const auto& spec : specs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw io::InputError("--also-output " + spec + ": expected DESCRIPTOR=CSV, e.g. cvfh=cvfh.csv");
    PartOutput p{spec.substr(0, eq), spec.substr(eq + 1)};
    const bool stock = opt.descriptor.size() > 4 && opt.descriptor.compare(opt.descriptor.size() - 4, 4, "-pcl") == 0;
    if (stock && p.descriptor == "cvfh") p.descriptor = "cvfh-pcl";
    if (p.csv == output || p.csv == "-")
      throw io::InputError("--also-output " + spec + ": give each part a file of its own, not --output's or -");
    parts.push_back(std::move(p));
  }
  return parts;
}

}  // namespace

int runDescribe(DescribeFlags& f) {
  if (f.output.empty()) throw io::InputError("--output is required (the features CSV to write)");
  const d::DescribeOptions opt = f.descriptor.resolved();
  f.batch.check();
  f.batch.load = f.rgbd.resolved();
  const io::Shard part = f.shard.empty() ? io::Shard{} : io::parseShard(f.shard);
  auto items = d::collectInputs(f.inputs, f.label);
  if (!f.matched.empty())
    spdlog::info("--matched: {} unmatched segments left out", keepMatchedSegments(items, f.matched));
  if (!(f.max_extent >= 0)) throw io::InputError("--max-extent must be a size in metres >= 0 (0: no limit)");
  if (f.max_extent > 0)
    spdlog::info("--max-extent: {} segments larger than {} m left out", dropLargeSegments(items, f.max_extent),
                 f.max_extent);
  nlohmann::json extra = {{"tool", "ccvfh-describe"}, {"skipped", nlohmann::json::array()}};
  if (f.partial_views < 0 || f.partial_views > 20) throw io::InputError("--partial-views must be in [0, 20]");
  if (f.partial_views > 0) {
    items = d::withPartialViews(items, f.partial_views);
    extra["partial_views"] = f.partial_views;
  }
  if (!f.shard.empty()) {  // even 0/1: a part with its record, so that `merge` takes it
    if (f.output == "-") throw io::InputError("--shard needs a file --output (a part carries a sidecar)");
    d::ShardSlice slice = d::takeShard(items, part, f.batch.load);
    items = std::move(slice.items);
    extra["shard"] = std::move(slice.record);
  }
  if (!d::descriptorIsDeterministic(opt.descriptor))
    spdlog::warn("{} (PCL's ESFEstimation) seeds rand() from the clock: rows differ between runs", opt.descriptor);
  const std::vector<PartOutput> parts = partOutputs(f.also_output, opt, f.output);
  std::vector<std::string> part_names;
  for (const auto& p : parts) part_names.push_back(p.descriptor);
  // One frame's objects, as the chain describes them: a helper thread's own arena was fresh
  // memory, and its page faults cost ccvfh-describe --jobs 2 about 5 ms of CPU on table_1_32's
  // 11 objects. Over the segments of 62 frames sharing the arena cost nothing either (task-clock
  // 3047/3003 ms own arenas, 2988/2985 shared), but batches keep the one-frame policy.
  if (f.inputs.size() == 1 && std::filesystem::exists(f.inputs[0] / "segments.json")) setUpForOneFrame();
  ProgressBar bar("describe");
  const std::vector<d::BatchResult> results = d::describeAllWithParts(items, opt, part_names, f.batch, bar.callback());
  bar.finish();
  const d::BatchResult& r = results.front();
  for (const auto& s : r.skipped) spdlog::warn("skipped {}: {}", s.id, s.reason);
  // One sidecar each, as a run of that descriptor alone writes it; all files renamed together.
  std::vector<nlohmann::json> extras(results.size(), extra);
  std::vector<io::FeatureTableFile> files;
  for (std::size_t k = 0; k < results.size(); ++k) {
    for (const auto& s : results[k].skipped) extras[k]["skipped"].push_back({{"id", s.id}, {"reason", s.reason}});
    files.push_back({k == 0 ? f.output : parts[k - 1].csv, &results[k].table, extras[k]});
  }
  if (f.output == "-") writeOutput("-", io::featureTableCsv(r.table));  // rows to read, not to train on
  else io::writeFeatureTables(files);
  if (r.table.rows() == 0) spdlog::warn("no object could be described: {} is empty", f.output.string());
  std::string also;
  for (const auto& p : parts) also += " and " + p.descriptor;
  spdlog::info("described {} of {} objects ({} skipped) with {}{} in {:.2f} s", r.table.rows(), items.size(),
               r.skipped.size(), opt.descriptor, also, elapsedSeconds());
  return 0;
}

void addPlotCommand(CLI::App& app, PlotFlags& f) {
  f.command = app.add_subcommand("plot", "Draw one object's descriptor as a bar chart with its parts marked");
  f.command->fallthrough();  // -v/-q/--version after "plot" go to the main app
  f.command->add_option("object", f.input, "object PCD")->required();
  f.command->add_option("--output", f.output, "PNG to write")->required();
  addDescriptorOptions(*f.command, f.descriptor);
}

int runPlot(const PlotFlags& f) {
  const d::DescribeOptions opt = f.descriptor.resolved();
  const auto cloud = io::loadCloud(f.input);
  std::vector<float> v;
  try { v = d::describeCloud(cloud, opt); }
  catch (const d::UnusableCloud& e) { throw io::InputError(f.input, e.what(), "plot another object"); }
  d::descriptorPlotModule().write(f.output, v, d::descriptorParts(opt.descriptor),
                                  opt.descriptor + ": " + f.input.filename().string());
  spdlog::info("wrote {} in {:.2f} s", f.output.string(), elapsedSeconds());
  return 0;
}

}  // namespace ccvfh::tools
