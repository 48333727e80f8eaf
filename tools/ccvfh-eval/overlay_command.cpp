// ccvfh-eval overlay: a frame with each segmented object tinted and captioned with its predicted
// class, to see at a glance what the classifier made of a scene.
#include <map>
#include <memory>

#include <spdlog/spdlog.h>

#include "eval_commands.hpp"
#include "evaluate/draw_module.hpp"
#include "io/png_codec.hpp"
#include "grasp/predictions.hpp"
#include "io/camera_intrinsics.hpp"
#include "io/cloud_io.hpp"
#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "segment/overlay.hpp"
#include "tool_runner.hpp"

namespace ccvfh::tools {

EvalCommand addOverlayCommand(CLI::App& parent) {
  struct Args { std::string segments, predictions, output, plan; };
  auto a = std::make_shared<Args>();
  EvalCommand c;
  c.app = parent.add_subcommand("overlay", "Draw a segmented frame with each object's predicted class written on it (unknown ones in grey)");
  c.app->add_option("SEGMENTS_DIR", a->segments, "ccvfh-segment folder of the frame")->required();
  c.app->add_option("--predictions", a->predictions, "predictions.csv from ccvfh-eval classify")->required();
  c.app->add_option("--output", a->output, "PNG to write")->required();
  c.app->add_option("--plan", a->plan, "plan.json (ccvfh-grasp): also draw each chosen grasp (finger footprints, closing line)");
  c.run = [a] {
    const std::filesystem::path file = std::filesystem::path(a->segments) / "segments.json";
    const nlohmann::json j = io::readJsonFile(file);
    if (!j.contains("input") || !j["input"].is_object()) throw io::InputError(file, "has no \"input\" object", "re-run ccvfh-segment");
    const auto scene = io::requireKey<std::string>(j["input"], "path", file);
    io::LoadOptions load;
    if (j["input"].contains("camera")) load.camera = io::cameraFromJson(j["input"]["camera"], file);
    if (j["input"].contains("depth_image")) load.depth = io::requireKey<std::string>(j["input"], "depth_image", file);
    const io::LoadedCloud loaded = io::loadCloud(scene, load);
    const segment::Segmentation seg = segment::readSegmentationLabels(a->segments, *loaded.cloud);
    std::map<std::string, std::string> predicted;
    for (const auto& p : grasp::readPredictions(a->predictions)) predicted[p.id] = p.predicted;
    std::vector<std::string> captions(seg.objects.size());
    std::vector<bool> greyed(seg.objects.size(), false);
    std::size_t shown = 0;
    for (std::size_t k = 0; k < captions.size(); ++k) {
      const auto it = predicted.find(scene + "#" + std::to_string(k + 1));
      if (it != predicted.end()) ++shown;
      captions[k] = it == predicted.end() ? "?" : it->second;
      greyed[k] = captions[k] == io::kUnknownLabel;  // no known object: drawn in grey
    }
    const nlohmann::json plan = a->plan.empty() ? nlohmann::json() : io::readJsonFile(a->plan);
    evaluate::GraspsToDraw grasps{&plan, a->plan, scene, loaded.camera};
    const io::RasterImage image =
        evaluate::drawSegmentOverlay(*loaded.cloud, seg, captions, greyed, a->plan.empty() ? nullptr : &grasps);
    if (!a->plan.empty()) spdlog::info("{}: {} grasps drawn", a->plan, grasps.drawn);
    io::writePng(a->output, image);
    spdlog::info("{}: {} of {} objects have a prediction; wrote {} in {:.2f} s", a->segments, shown, captions.size(),
                 a->output, elapsedSeconds());
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
