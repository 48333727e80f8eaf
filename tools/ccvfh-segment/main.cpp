// ccvfh-segment: support plane(s) out, one PCD per object above it, labels.pcd and segments.json;
// for one scene or many (one sub-folder each).
#include <optional>

#include <spdlog/spdlog.h>

#include "io/input_error.hpp"
#include "progress_bar.hpp"
#include "rgbd_input_options.hpp"
#include "segment/scene_batch.hpp"
#include "segment_cli.hpp"
#include "tool_runner.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Segment the objects standing on a table in RGB-D scenes.\n"
               "Example: ccvfh-segment scene.pcd --output segments/ --overlay segments/overlay.png\n"
               "         ccvfh-segment frames/*.png --output segments/ --jobs 2   (segments/<name>/ per frame)",
               "ccvfh-segment"};
  ccvfh::tools::addCommonOptions(app);
  std::vector<std::filesystem::path> scenes;
  std::string output, overlay, shard;
  app.add_option("SCENE", scenes, "scene PCDs (organised or not, NaNs allowed) or colour PNG/JPEGs of RGB-D pairs")
      ->required();
  app.add_option("--output", output, "output folder: object_NNN.pcd, labels.pcd, segments.json; with several scenes "
                                     "one sub-folder per scene, named from its file")->required();
  app.add_option("--overlay", overlay, "also write the frame with each object tinted and numbered (PNG); with "
                                       "several scenes, a PNG of this file name in each scene's folder");
  ccvfh::segment::SceneBatchOptions batch;
  app.add_option("--jobs", batch.jobs, "scenes segmented at once (outputs are the same for any value)")->capture_default_str();
  app.add_option("--shard", shard, "I/N: segment only the I-th of N contiguous slices of the scenes sorted by path "
                                   "(0-based), into the folders the whole list gets");
  app.add_flag("--strict", batch.strict, "with several scenes, stop (exit 2) at a bad one instead of skipping it");
  ccvfh::segment::SegmentOptions opt;
  ccvfh::tools::addSegmentOptions(app, opt);
  ccvfh::tools::RgbdInputFlags rgbd;
  ccvfh::tools::addRgbdInputOptions(app, rgbd, true);
  return ccvfh::tools::runTool(app, argc, argv, [&] {
    batch.load = rgbd.resolved();
    batch.tool = "ccvfh-segment " CCVFH_VERSION;
    const auto part = shard.empty() ? std::optional<ccvfh::io::Shard>() : ccvfh::io::parseShard(shard);
    auto jobs = ccvfh::segment::sceneJobs(scenes, output, overlay);
    if (jobs.size() > 1 && !rgbd.depth.empty()) throw ccvfh::io::InputError("--depth names one depth image: give one scene");
    if (part) jobs = ccvfh::segment::shardJobs(std::move(jobs), *part);
    if (ccvfh::segment::oneSceneAtATime(jobs, batch)) ccvfh::tools::setUpForOneFrame();
    ccvfh::tools::ProgressBar bar("segment");
    const auto outcomes = ccvfh::segment::segmentScenes(jobs, opt, batch, jobs.size() > 1 ? bar.callback() : nullptr);
    bar.finish();
    std::size_t failed = 0;
    for (const auto& o : outcomes) {
      for (const auto& w : o.warnings) spdlog::warn("{}: {}", o.scene, w);
      if (!o.error.empty()) { spdlog::warn("skipped {}", o.error); ++failed; continue; }
      spdlog::info("{}: {} object(s), {} plane(s) removed, method {}", o.scene, o.objects, o.planes, o.method);
    }
    spdlog::info("segmented {} of {} scene(s) ({} failed) in {:.2f} s", outcomes.size() - failed, outcomes.size(), failed,
                 ccvfh::tools::elapsedSeconds());
    return failed == 0 ? 0 : 3;
  });
}
