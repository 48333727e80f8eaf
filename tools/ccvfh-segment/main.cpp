// ccvfh-segment: support plane(s) out, one PCD per object above it, labels.pcd and segments.json.
#include <spdlog/spdlog.h>

#include "io/cloud_io.hpp"
#include "io/input_error.hpp"
#include "progress_bar.hpp"
#include "rgbd_input_options.hpp"
#include "segment/segments_file.hpp"
#include "segment_cli.hpp"
#include "tool_runner.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Segment the objects standing on a table in an RGB-D scene.\n"
               "Example: ccvfh-segment scene.pcd --output segments/ --overlay segments/overlay.png",
               "ccvfh-segment"};
  ccvfh::tools::addCommonOptions(app);
  std::string scene, output, overlay;
  app.add_option("SCENE", scene, "scene PCD (organised or not, NaNs allowed) or the colour PNG/JPEG of an RGB-D pair")
      ->required();
  app.add_option("--output", output, "output folder: object_NNN.pcd, labels.pcd, segments.json")->required();
  app.add_option("--overlay", overlay, "also write the frame with each object tinted and numbered (PNG)");
  ccvfh::segment::SegmentOptions opt;
  ccvfh::tools::addSegmentOptions(app, opt);
  ccvfh::tools::RgbdInputFlags rgbd;
  ccvfh::tools::addRgbdInputOptions(app, rgbd, true);
  return ccvfh::tools::runTool(app, argc, argv, [&] {
    opt.check();
    const ccvfh::io::LoadedCloud loaded = ccvfh::io::loadCloud(scene, rgbd.resolved());
    ccvfh::segment::Segmentation seg;
    try {
      seg = ccvfh::segment::segmentScene(*loaded.cloud, opt);
    } catch (const ccvfh::io::InputError& e) {
      throw ccvfh::io::InputError(scene, e.what());  // name the file in the one-line message
    }
    for (const auto& w : seg.warnings) spdlog::warn("{}: {}", scene, w);
    const ccvfh::segment::SceneInput input{scene, &loaded};
    ccvfh::segment::writeSegmentation(output, input, opt, seg, "ccvfh-segment " CCVFH_VERSION);
    if (!overlay.empty()) ccvfh::segment::writeOverlay(overlay, *loaded.cloud, seg);
    spdlog::info("{}: {} object(s), {} plane(s) removed, method {} in {:.2f} s", scene, seg.objects.size(),
                 seg.planes.size(), seg.method, ccvfh::tools::elapsedSeconds());
    return 0;
  });
}
