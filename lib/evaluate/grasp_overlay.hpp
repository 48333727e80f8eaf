#pragma once
// Drawing the chosen grasps of a plan.json on the frame they were planned in (ccvfh-eval overlay
// --plan): each finger's footprint (its box at the grasp, open as planned, projected into the
// image), the closing line between the fingers, and the grasp point.
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "io/camera_intrinsics.hpp"

namespace ccvfh::evaluate {

// Draws every planned object of `plan` whose scene is `input_path` (plan scenes[].input_path).
// Returns how many were drawn. Built into the drawing module: the tool calls drawSegmentOverlay
// with GraspsToDraw (draw_module.hpp).
int renderGrasps(cv::Mat& bgr, const nlohmann::json& plan, const std::string& plan_name, const std::string& input_path,
               const io::CameraIntrinsics& camera);

}  // namespace ccvfh::evaluate
