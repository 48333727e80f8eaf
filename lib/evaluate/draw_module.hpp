#pragma once
// ccvfh-eval draws (a confusion matrix when classify scores labelled rows, the frame and the
// grasps of `overlay`) with OpenCV's imgproc, whose libraries cost a few milliseconds of every start
// of the tool, a classify that draws nothing included. The drawing is built as the module
// libccvfh_evaluate_draw.so and loaded on first use (io/optional_module.hpp), as the segment
// overlay and the descriptor plot are.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluate/classification_metrics.hpp"
#include "io/camera_intrinsics.hpp"
#include "io/raster_image.hpp"
#include "segment/segmentation.hpp"

namespace ccvfh::evaluate {

// The chosen grasps of a plan.json to draw on the frame they were planned in (ccvfh-eval overlay
// --plan): each finger's footprint, the closing line between the fingers, and the grasp point.
struct GraspsToDraw {
  const nlohmann::json* plan = nullptr;
  std::string plan_name;   // for messages
  std::string input_path;  // the frame's: plan scenes[].input_path
  io::CameraIntrinsics camera;
  int drawn = 0;           // set: how many objects' grasps were drawn
};

// Across the module's boundary only rasters (RGB, as io::encodePng takes them) pass, so that
// the tool itself links no OpenCV.
struct EvaluateDrawModule {
  std::size_t metrics_size = 0;  // what the loader checks: a module of another build is refused
  io::RasterImage (*confusion)(const ClassificationMetrics& m, const std::string& title) = nullptr;
  io::RasterImage (*overlay)(const io::Cloud& cloud, const segment::Segmentation& seg,
                             const std::vector<std::string>& captions, const std::vector<bool>& greyed,
                             GraspsToDraw* grasps) = nullptr;
};

inline constexpr const char* kEvaluateDrawModule = "libccvfh_evaluate_draw.so";
inline constexpr const char* kEvaluateDrawEntry = "ccvfh_evaluate_draw_module";

// The module's table, loaded on the first call; throws io::InputError when it cannot be.
const EvaluateDrawModule& evaluateDrawModule();

// segment::renderOverlay (segment/overlay.hpp) through the module: the frame with each object
// tinted and captioned, and the grasps of `grasps` when it is given.
io::RasterImage drawSegmentOverlay(const io::Cloud& cloud, const segment::Segmentation& seg,
                                   const std::vector<std::string>& captions, const std::vector<bool>& greyed,
                                   GraspsToDraw* grasps = nullptr);

}  // namespace ccvfh::evaluate
