#include "grasp/plan_check.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "grasp/planner.hpp"
#include "io/input_error.hpp"

namespace ccvfh::grasp {
namespace {

using nlohmann::json;

bool readNumbers(const json& j, std::size_t n, double* out) {
  if (!j.is_array() || j.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!j[i].is_number()) return false;
    out[i] = j[i].get<double>();
  }
  return true;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

Eigen::Isometry3d waypointPose(const json& w) {
  double pos[3], rot[9];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (!readNumbers(w.value("tool_position_base", json()), 3, pos) || !w.contains("tool_rotation_base") ||
      !w["tool_rotation_base"].is_array() || w["tool_rotation_base"].size() != 3 ||
      !readNumbers(w["tool_rotation_base"][0], 3, rot) || !readNumbers(w["tool_rotation_base"][1], 3, rot + 3) ||
      !readNumbers(w["tool_rotation_base"][2], 3, rot + 6))
    throw std::invalid_argument("malformed waypoint");
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = rot[3 * r + c];
  return t;
}

// The scenes of a plan, read again (segments.json and the cloud the plan recorded) for the
// collision re-check; each once.
class SceneCache {
 public:
  explicit SceneCache(const json& plan) {
    if (plan.contains("scenes") && plan["scenes"].is_array())
      for (const json& s : plan["scenes"])
        if (s.is_object() && s.value("segments", json()).is_string() && s.value("cloud", json()).is_string())
          clouds_[s["segments"].get<std::string>()] = s["cloud"].get<std::string>();
  }
  struct Entry {
    SegmentedScene scene;
    SceneGeometry geometry;
  };
  const Entry* get(const std::string& segments, const RobotModel& robot) {
    auto it = scenes_.find(segments);
    if (it != scenes_.end()) return it->second.get();
    const auto c = clouds_.find(segments);
    if (c == clouds_.end()) return nullptr;
    auto e = std::make_unique<Entry>();
    e->scene = readSegments(segments);
    loadScenePoints(e->scene, c->second);
    e->geometry = sceneGeometry(e->scene, robot);
    return (scenes_[segments] = std::move(e)).get();
  }

 private:
  std::map<std::string, std::string> clouds_;
  std::map<std::string, std::unique_ptr<Entry>> scenes_;
};

// Re-runs the candidate checks (width, swept gripper against the scene, table) on the grasp the
// plan chose; empty when it passes.
std::string collisionFailure(const json& plan, const json& o, const RobotModel& robot, SceneCache& cache) {
  const std::string segments = o.value("segments", std::string());
  const SceneCache::Entry* entry = cache.get(segments, robot);
  if (!entry) return "the plan records no scene cloud for " + segments;
  std::size_t k = entry->scene.objects.size();
  for (std::size_t i = 0; i < entry->scene.objects.size(); ++i)
    if (entry->scene.objects[i].id == o.value("object", -1)) k = i;
  if (k == entry->scene.objects.size()) return "object " + std::to_string(o.value("object", -1)) + " is not in " + segments;
  PlanOptions options;
  const json settings = plan.value("settings", json::object()).value("candidates", json::object());
  options.candidates.collision_margin = settings.value("collision_margin", options.candidates.collision_margin);
  options.candidates.table_clearance = settings.value("table_clearance", options.candidates.table_clearance);
  options.candidates.table_band = settings.value("table_band", options.candidates.table_band);
  Eigen::Isometry3d grasp, pre;
  bool has_grasp = false, has_pre = false;
  for (const json& w : o["waypoints"]) {
    if (w.value("name", "") == "grasp") grasp = waypointPose(w), has_grasp = true;
    if (w.value("name", "") == "pre_grasp") pre = waypointPose(w), has_pre = true;
  }
  if (!has_grasp || !has_pre) return "no grasp / pre_grasp waypoint";
  const Eigen::Vector3d back = grasp.translation() - robot.approach_offset * grasp.linear().col(2);
  if ((pre.translation() - back).norm() > 1e-6 || poseError(pre, grasp).rotation > 1e-6)
    return "pre_grasp is not approach_offset back along the grasp's approach (the swept path is not the checked one)";
  GraspScene gs = graspScene(entry->scene, k, entry->geometry, robot, options);
  GraspCandidate c;
  c.approach = o["grasp"].value("approach", std::string());
  c.pose = grasp;
  checkCandidate(c, gs, robot.gripper, robot.approach_offset, options.candidates);
  if (c.status != "ok") return "collision check: " + c.status + " (" + c.detail + ")";
  return "";
}

}  // namespace

void CheckOptions::check() const {
  if (!(position_tolerance > 0) || !(rotation_tolerance > 0))
    throw io::InputError("--check tolerances must be > 0");
}

CheckReport checkPlan(const json& plan, const std::string& name, const RobotModel& robot, const CheckOptions& options) {
  options.check();
  auto bad = [&](const std::string& what) {
    throw io::InputError(name, what, "expected a plan.json written by ccvfh-grasp");
  };
  if (!plan.is_object() || !plan.contains("objects") || !plan["objects"].is_array()) bad("has no \"objects\" array");
  CheckReport report;
  SceneCache cache(plan);
  for (std::size_t k = 0; k < plan["objects"].size(); ++k) {
    const json& o = plan["objects"][k];
    if (!o.is_object() || !o.contains("waypoints") || !o["waypoints"].is_array() || !o.contains("status") ||
        !o["status"].is_string())
      bad("objects[" + std::to_string(k) + "] lacks \"status\" or \"waypoints\"");
    const std::string id = o.contains("id") && o["id"].is_string() ? o["id"].get<std::string>()
                                                                    : "objects[" + std::to_string(k) + "]";
    const bool planned = o["status"] == "planned";
    if (planned && o["waypoints"].empty()) report.failures.push_back(id + ": status planned but no waypoints");
    ++report.objects;
    for (const json& w : o["waypoints"]) {
      const std::string wname = w.contains("name") && w["name"].is_string() ? w["name"].get<std::string>() : "?";
      const std::string where = id + " " + wname + ": ";
      if (!w.contains("joints")) {
        if (planned) report.failures.push_back(where + "planned object without joints");
        continue;
      }
      ++report.waypoints;
      Joints q;
      double pos[3], rot[9];
      if (!readNumbers(w["joints"], 6, q.data())) {
        report.failures.push_back(where + "joints are not 6 numbers");
        continue;
      }
      if (!w.contains("tool_position_base") || !readNumbers(w["tool_position_base"], 3, pos) ||
          !w.contains("tool_rotation_base") || !w["tool_rotation_base"].is_array() ||
          w["tool_rotation_base"].size() != 3 || !readNumbers(w["tool_rotation_base"][0], 3, rot) ||
          !readNumbers(w["tool_rotation_base"][1], 3, rot + 3) || !readNumbers(w["tool_rotation_base"][2], 3, rot + 6)) {
        report.failures.push_back(where + "tool_position_base / tool_rotation_base missing or malformed");
        continue;
      }
      bool finite = true;
      for (double v : q) finite = finite && std::isfinite(v);
      if (!finite) {
        report.failures.push_back(where + "a joint is not finite");
        continue;
      }
      for (int j = 0; j < 6; ++j)
        if (q[j] < robot.lower[j] || q[j] > robot.upper[j])
          report.failures.push_back(where + "joint " + std::to_string(j + 1) + " = " + fmt(q[j]) +
                                    " rad is outside the limits [" + fmt(robot.lower[j]) + ", " +
                                    fmt(robot.upper[j]) + "]");
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) target.linear()(r, c) = rot[3 * r + c];
      const PoseError e = poseError(robot.toolPose(q), target);
      if (!(e.position <= options.position_tolerance))
        report.failures.push_back(where + "forward kinematics puts the tool " + fmt(e.position) +
                                  " m from the waypoint (tolerance " + fmt(options.position_tolerance) + ")");
      if (!(e.rotation <= options.rotation_tolerance))
        report.failures.push_back(where + "forward kinematics turns the tool " + fmt(e.rotation) +
                                  " rad from the waypoint (tolerance " + fmt(options.rotation_tolerance) + ")");
    }
    // The grasp waypoint must sit on the grasp point, itself the camera centroid mapped by this
    // robot's camera_to_base: catches a plan made with another calibration.
    if (planned && o.contains("grasp") && o["grasp"].is_object()) {
      double pc[3], pb[3];
      if (readNumbers(o["grasp"].value("point_camera", json()), 3, pc) &&
          readNumbers(o["grasp"].value("point_base", json()), 3, pb)) {
        const Eigen::Vector3d mapped = robot.camera_to_base * Eigen::Vector3d(pc[0], pc[1], pc[2]);
        const double d = (mapped - Eigen::Vector3d(pb[0], pb[1], pb[2])).norm();
        if (!(d <= options.position_tolerance))
          report.failures.push_back(id + ": grasp.point_base is " + fmt(d) +
                                    " m from camera_to_base * point_camera (plan made with another robot.json?)");
        for (const json& w : o["waypoints"]) {
          double wp[3];
          if (w.value("name", "") == "grasp" && readNumbers(w.value("tool_position_base", json()), 3, wp) &&
              !((Eigen::Vector3d(wp[0], wp[1], wp[2]) - Eigen::Vector3d(pb[0], pb[1], pb[2])).norm() <=
                options.position_tolerance))
            report.failures.push_back(id + " grasp: the tool is not at grasp.point_base");
        }
      } else {
        report.failures.push_back(id + ": grasp.point_camera / point_base missing or malformed");
      }
      // Plans of the search planner were checked for collisions: check them again.
      if (o["grasp"].contains("approach") && o["grasp"].contains("candidates")) {
        ++report.collision_checked;
        try {
          const std::string f = collisionFailure(plan, o, robot, cache);
          if (!f.empty()) report.failures.push_back(id + ": " + f);
        } catch (const std::invalid_argument&) {
          report.failures.push_back(id + ": grasp / pre_grasp waypoint malformed");
        }
      }
    }
  }
  return report;
}

}  // namespace ccvfh::grasp
