// The grasps drawn on a frame (grasp_overlay.hpp), built into the drawing module (draw_module.hpp).
#include "evaluate/grasp_overlay.hpp"

#include <vector>

#include <opencv2/imgproc.hpp>

#include "grasp/gripper.hpp"
#include "grasp/robot_model.hpp"

namespace ccvfh::evaluate {

int renderGrasps(cv::Mat& bgr, const nlohmann::json& plan, const std::string& plan_name, const std::string& input_path,
                 const io::CameraIntrinsics& camera) {
  const grasp::RobotModel robot = grasp::parseRobot(plan.at("robot"), plan_name);
  const Eigen::Isometry3d base_to_camera = robot.camera_to_base.inverse();
  auto pixel = [&](const Eigen::Vector3d& p) {
    return cv::Point(static_cast<int>(std::lround(camera.fx * p.x() / p.z() + camera.cx)),
                     static_cast<int>(std::lround(camera.fy * p.y() / p.z() + camera.cy)));
  };
  int drawn = 0;
  for (const auto& o : plan.at("objects")) {
    if (o.value("status", "") != "planned" || o.value("id", "").rfind(input_path + "#", 0) != 0) continue;
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    bool found = false;
    for (const auto& w : o.at("waypoints"))
      if (w.value("name", "") == "grasp") {
        for (int i = 0; i < 3; ++i) {
          g.translation()[i] = w.at("tool_position_base").at(i).get<double>();
          for (int j = 0; j < 3; ++j) g.linear()(i, j) = w.at("tool_rotation_base").at(i).at(j).get<double>();
        }
        found = true;
      }
    if (!found) continue;
    const Eigen::Isometry3d tool_to_camera = base_to_camera * g;
    const double opening = o.at("grasp").value("opening", robot.gripper.max_opening);
    const auto boxes = grasp::gripperBoxes(robot.gripper, opening);
    const cv::Scalar colour(40, 220, 255);  // BGR: amber
    for (int f = 0; f < 2; ++f) {
      std::vector<cv::Point> corners, hull;
      for (int c = 0; c < 8; ++c) {
        const grasp::ToolBox& b = boxes[static_cast<std::size_t>(f)];
        const Eigen::Vector3d t((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                                (c & 4) ? b.max.z() : b.min.z());
        corners.push_back(pixel(tool_to_camera * t));
      }
      cv::convexHull(corners, hull);
      cv::polylines(bgr, std::vector<std::vector<cv::Point>>{hull}, true, colour, 2, cv::LINE_AA);
    }
    const double half = opening / 2 + robot.gripper.finger_thickness / 2;
    cv::line(bgr, pixel(tool_to_camera * Eigen::Vector3d(0, -half, 0)), pixel(tool_to_camera * Eigen::Vector3d(0, half, 0)),
             colour, 1, cv::LINE_AA);
    cv::circle(bgr, pixel(tool_to_camera.translation()), 3, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
    ++drawn;
  }
  return drawn;
}

}  // namespace ccvfh::evaluate
