#include "grasp/planner.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <system_error>

#include <Eigen/Eigenvalues>

#include "io/feature_table.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/math_constants.hpp"
#include "io/parallel_for.hpp"

namespace ccvfh::grasp {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

Eigen::Vector3d vec3(const json& j, const std::string& what, const fs::path& file) {
  if (!j.is_array() || j.size() != 3) throw io::InputError(file, what + " must be an array of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) throw io::InputError(file, what + " must be an array of 3 numbers");
    v[i] = j[i].get<double>();
  }
  if (!v.allFinite()) throw io::InputError(file, what + " is not finite");
  return v;
}

// Yaw of a horizontal line (either direction) folded into (-pi/2, pi/2]: a parallel gripper
// closes the same way at yaw and yaw + pi, and this keeps the wrist turn small and unique.
double foldYaw(double yaw) {
  double y = wrapToPi(yaw);
  if (y > kPi / 2) y -= kPi;
  if (y <= -kPi / 2) y += kPi;
  return y;
}

double jointDistance(const Joints& a, const Joints& b) {
  double s = 0;
  for (int i = 0; i < 6; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// A solved waypoint: every IK solution, the chosen one and why.
struct WaypointChoice {
  IkResult ik;
  int chosen = -1;
  std::string rule;
  double distance = 0;
};

WaypointChoice chooseSolution(const RobotModel& robot, const Eigen::Isometry3d& tool_pose, const Joints& previous,
                              const std::string& previous_name, const PlanOptions& options) {
  IkOptions ik = options.ik;
  ik.reference = previous;  // whole-turn copies nearest the previous joints; wrist singular: keep q6
  WaypointChoice c;
  c.ik = solveIk(robot.dh, robot.lower, robot.upper, tool_pose * robot.tool.inverse(), ik);
  if (c.ik.count == 0) return c;
  int elbow_up = 0;
  for (int i = 0; i < c.ik.count; ++i) elbow_up += c.ik.solutions[i].elbow_up;
  const bool restrict = options.prefer_elbow_up && elbow_up > 0;
  double best = 1e300;
  for (int i = 0; i < c.ik.count; ++i) {
    if (restrict && !c.ik.solutions[i].elbow_up) continue;
    const double d = jointDistance(c.ik.solutions[i].q, previous);
    if (d < best) best = d, c.chosen = i;  // strict '<': ties go to the lower index
  }
  c.distance = best;
  const std::string n = std::to_string(c.ik.count);
  c.rule = "within joint limits (" + n + " solutions)";
  if (options.prefer_elbow_up)
    c.rule += restrict ? ", elbow up (" + std::to_string(elbow_up) + ")" : ", no elbow-up solution: any elbow";
  c.rule += ", nearest to " + previous_name;
  return c;
}

struct PredictionIndex {
  std::map<std::string, std::size_t> exact, normalised;
  std::map<std::string, std::vector<std::size_t>> suffix;
};

// "path#k" with the path made absolute against the current directory and normalised
// (symlinks, "./", "../" resolved as far as the file system allows); empty when there is no '#'.
std::string normalisedId(const std::string& id) {
  const auto hash = id.rfind('#');
  if (hash == std::string::npos) return {};
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(fs::path(id.substr(0, hash)), ec), ec);
  if (ec) p = fs::absolute(fs::path(id.substr(0, hash))).lexically_normal();
  return p.string() + id.substr(hash);
}

PredictionIndex indexPredictions(const std::vector<Prediction>& predictions) {
  PredictionIndex ix;
  for (std::size_t i = 0; i < predictions.size(); ++i) {
    const std::string& id = predictions[i].id;
    ix.exact[id] = i;
    const std::string norm = normalisedId(id);
    if (!norm.empty()) ix.normalised.emplace(norm, i);
    const auto hash = id.rfind('#');
    if (hash != std::string::npos) ix.suffix[id.substr(hash)].push_back(i);
  }
  return ix;
}

// Finds the prediction of one object: exact id, then the same file spelt differently, then (one
// scene only) the unique prediction ending in "#k". Returns the index or -1 with `how` set.
long findPrediction(const PredictionIndex& ix, const std::string& id, int object_id, bool single_scene,
                    std::string& how) {
  if (auto it = ix.exact.find(id); it != ix.exact.end()) return how = "exact", static_cast<long>(it->second);
  if (auto it = ix.normalised.find(normalisedId(id)); it != ix.normalised.end())
    return how = "normalised path", static_cast<long>(it->second);
  if (single_scene) {
    auto it = ix.suffix.find("#" + std::to_string(object_id));
    if (it != ix.suffix.end() && it->second.size() == 1) return how = "#id suffix", static_cast<long>(it->second[0]);
    if (it != ix.suffix.end()) return how = "ambiguous: several predictions end in #" + std::to_string(object_id), -1;
  }
  return how = "no prediction with this id", -1;
}

json waypointJson(const std::string& name, const Eigen::Isometry3d& pose, const WaypointChoice& c,
                  const Joints& previous) {
  json w;
  w["name"] = name;
  w["tool_position_base"] = vectorJson(pose.translation());
  w["tool_rotation_base"] = rotationJson(pose.linear());
  w["solutions"] = json::array();
  for (int i = 0; i < c.ik.count; ++i) {
    const IkSolution& s = c.ik.solutions[i];
    w["solutions"].push_back({{"joints", jointsJson(s.q)},
                              {"elbow_up", s.elbow_up},
                              {"wrist_singular", s.wrist_singular},
                              {"distance_to_previous", jointDistance(s.q, previous)}});
  }
  w["ik"] = {{"branches", c.ik.analytic},
             {"dropped_by_limits", c.ik.dropped_by_limits},
             {"dropped_by_fk", c.ik.dropped_by_fk},
             {"duplicates", c.ik.duplicates}};
  if (c.chosen >= 0) {
    w["chosen"] = c.chosen;
    w["rule"] = c.rule;
    w["joints"] = jointsJson(c.ik.solutions[c.chosen].q);
  } else {
    w["chosen"] = nullptr;
    w["reason"] = c.ik.reason;
  }
  return w;
}

// Waypoints solved in order from `previous`; stops at the first one without IK.
struct Solved {
  json waypoints = json::array();
  std::string failure;  // "<waypoint>: <IK reason>", empty when all are solved
  Joints last{};
};

Solved solveWaypoints(const std::vector<std::pair<std::string, Eigen::Isometry3d>>& targets, const RobotModel& robot,
                      const Joints& previous, const std::string& previous_name, const PlanOptions& options) {
  Solved s;
  Joints prev = previous;
  std::string prev_name = previous_name;
  for (const auto& [name, pose] : targets) {
    const WaypointChoice c = chooseSolution(robot, pose, prev, prev_name, options);
    s.waypoints.push_back(waypointJson(name, pose, c, prev));
    if (c.chosen < 0) {
      s.failure = name + ": " + c.ik.reason;
      return s;
    }
    prev = c.ik.solutions[c.chosen].q;
    prev_name = name;
  }
  s.last = prev;
  return s;
}

json candidateJson(const GraspCandidate& c) {
  return {{"approach", c.approach},
          {"yaw", c.yaw},
          {"approach_direction_base", vectorJson(c.pose.linear().col(2))},
          {"closing_direction_base", vectorJson(c.pose.linear().col(1))},
          {"width", c.width},
          {"opening", c.opening},
          {"status", c.status},
          {"detail", c.detail}};
}

// One object's candidates in order of preference, each checked for width, collisions and the
// table: all that the search needs of its geometry. None of it depends on the arm's joints, so
// the objects are checked on several threads before the search goes through them in turn.
struct CheckedCandidates {
  Eigen::Vector3d grasp_point = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
  ObjectExtent extent;
  std::vector<GraspCandidate> candidates;
};

CheckedCandidates checkCandidates(const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                                  const RobotModel& robot, const PlanOptions& options) {
  GraspScene gs = graspTarget(scene, k, geometry, robot, options);
  bool has_obstacles = false;
  std::vector<GraspCandidate> cands = graspCandidates(gs.grasp_point, Eigen::Vector3d::Zero(), gs, options.candidates);
  for (GraspCandidate& c : cands) {
    checkCandidate(c, gs, robot.gripper, robot.approach_offset, options.candidates);
    // The width, table and palm checks come before the obstacles' and do not read them, so a
    // candidate they refuse is refused as with them; the first that passes them is checked again
    // with the obstacles, gathered then. Too wide at every approach, an object never needs them.
    if (c.status == "ok" && !has_obstacles) {
      addObstacles(gs, scene, k, geometry, robot, options);
      has_obstacles = true;
      checkCandidate(c, gs, robot.gripper, robot.approach_offset, options.candidates);
    }
  }
  return {gs.grasp_point, gs.up, std::move(gs.extent), std::move(cands)};
}

// The search planner for one object: of its checked candidates, the first that passed the checks
// and has IK for all five waypoints is taken.
Solved searchGrasp(const SegmentedObject& object, CheckedCandidates& checked, const RobotModel& robot,
                   const PlanOptions& options, const PlacePose& place, const Joints& previous,
                   const std::string& previous_name, json& o) {
  const ObjectExtent& x = checked.extent;
  std::vector<GraspCandidate>& cands = checked.candidates;
  Solved best;
  int chosen = -1;
  std::map<std::string, int> seen;
  std::string first_unreachable, first_collision;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    GraspCandidate& c = cands[i];
    if (c.status == "ok" && chosen < 0) {
      const Eigen::Vector3d a = c.pose.linear().col(2);
      Eigen::Isometry3d pre = c.pose, lift = c.pose, place_pose = c.pose;
      pre.translation() -= robot.approach_offset * a;
      lift.translation() += robot.lift_offset * checked.up;
      if (c.approach == "top_down") {
        place_pose = topDownToolPose(place.position, place.yaw);
      } else {  // held from the side: put down upright, approach turned to the place yaw
        const Eigen::Vector3d pa(std::cos(place.yaw), std::sin(place.yaw), 0);
        place_pose = toolPose(place.position, pa, Eigen::Vector3d::UnitZ().cross(pa));
      }
      Eigen::Isometry3d pre_place = place_pose;
      pre_place.translation() += robot.approach_offset * Eigen::Vector3d::UnitZ();
      Solved s = solveWaypoints({{"pre_grasp", pre}, {"grasp", c.pose}, {"lift", lift}, {"pre_place", pre_place},
                                 {"place", place_pose}},
                                robot, previous, previous_name, options);
      if (s.failure.empty()) {
        chosen = static_cast<int>(i);
        best = std::move(s);
      } else {
        c.status = "unreachable";
        c.detail = s.failure;
        if (first_unreachable.empty()) first_unreachable = s.failure;
        if (best.waypoints.empty()) best = std::move(s);  // kept to show how far it got
      }
    } else if (c.status != "ok" && c.status != "too_wide" && first_collision.empty()) {
      first_collision = c.approach + " at yaw " + std::to_string(c.yaw) + ": " + c.detail;
    }
    ++seen[c.status];
  }
  json cj = json::array();
  for (const auto& c : cands) cj.push_back(candidateJson(c));
  json& grasp = o["grasp"];
  grasp["point_camera"] = vectorJson(robot.camera_to_base.inverse() * checked.grasp_point);
  grasp["point_base"] = vectorJson(checked.grasp_point);
  grasp["visible_centroid_camera"] = vectorJson(object.centroid);
  grasp["extent"] = {{"shape", x.shape}, {"fit_rms", x.rms}, {"height", x.height},
                     {"centre_base", vectorJson(x.centre)}};
  grasp["candidates"] = cj;
  grasp["chosen"] = chosen < 0 ? json(nullptr) : json(chosen);
  o["waypoints"] = best.waypoints;
  if (chosen >= 0) {
    const GraspCandidate& c = cands[static_cast<std::size_t>(chosen)];
    grasp["approach"] = c.approach;
    grasp["yaw"] = c.yaw;
    grasp["closing_direction_base"] = vectorJson(c.pose.linear().col(1));
    grasp["approach_direction_base"] = vectorJson(c.pose.linear().col(2));
    grasp["width"] = c.width;
    grasp["opening"] = c.opening;
    o["status"] = "planned";
    return best;
  }
  if (seen["too_wide"] == static_cast<int>(cands.size())) {
    o["status"] = "too_wide";
    o["reason"] = cands.empty() ? "no candidates" : cands.front().detail + " at every approach";
  } else if (first_unreachable.empty()) {
    o["status"] = "collides";
    o["reason"] = "every approach collides (" + std::to_string(seen["collides"]) + " with other objects, " +
                  std::to_string(seen["below_table"]) + " with the table, " +
                  std::to_string(seen["palm_hits_object"]) + " with the object itself, " +
                  std::to_string(seen["too_wide"]) + " too wide); first: " + first_collision;
  } else {
    o["status"] = "unreachable";
    o["reason"] = "every collision-free approach is unreachable; first: " + first_unreachable;
  }
  return best;
}

json sceneJson(const SegmentedScene& scene, const RobotModel& robot, json& warnings) {
  json s = {{"segments", scene.segments_file.string()}, {"input_path", scene.input_path},
            {"objects", scene.objects.size()}};
  s["cloud"] = scene.has_points ? json(scene.cloud) : json(nullptr);
  if (!scene.has_plane) {
    s["table"] = nullptr;
    return s;
  }
  // The support plane in the base frame: a sanity check of camera_to_base (a level table top
  // should come out with its normal along base +z).
  const Eigen::Vector3d n_cam = scene.plane.head<3>();
  const double norm = n_cam.norm();
  const Eigen::Vector3d n = robot.camera_to_base.linear() * (n_cam / norm);
  const Eigen::Vector3d p0 = robot.camera_to_base * (-(scene.plane[3] / norm) * (n_cam / norm));
  const double tilt = std::acos(std::min(1.0, std::abs(n.z()))) * 180 / kPi;
  json table = {{"normal_base", vectorJson(n)}, {"tilt_degrees", tilt}};
  table["height_at_base_axis"] = std::abs(n.z()) > 1e-6 ? json(n.dot(p0) / n.z()) : json(nullptr);
  s["table"] = table;
  if (tilt > 10)
    warnings.push_back(scene.segments_file.string() + ": the support plane is tilted " + std::to_string(tilt) +
                       " degrees from base horizontal: is camera_to_base right?");
  return s;
}

}  // namespace

void PlanOptions::check() const {
  if (!(round_ratio > 0 && round_ratio <= 1)) throw io::InputError("--round-ratio must be in (0, 1]");
  if (grasp_point != "object-centre" && grasp_point != "visible-centroid")
    throw io::InputError("--grasp-point must be object-centre or visible-centroid (it is \"" + grasp_point + "\")");
  if (approach != "search" && approach != "paper")
    throw io::InputError("--approach must be search or paper (it is \"" + approach + "\")");
  if (jobs < 0) throw io::InputError("--jobs must be 0 (all cores) or more (it is " + std::to_string(jobs) + ")");
  candidates.check();
  ik.check();
}

SegmentedScene readSegments(const fs::path& file) {
  const json j = io::readJsonFile(file);
  SegmentedScene s;
  s.segments_file = file;
  const json input = io::requireKey<json>(j, "input", file);
  s.input_path = io::requireKey<std::string>(input, "path", file);
  if (input.contains("depth_image")) s.depth_image = io::requireKey<std::string>(input, "depth_image", file);
  if (input.contains("camera")) s.camera = input["camera"];
  if (j.contains("plane") && !j["plane"].is_null()) {
    const json& plane = j["plane"];
    const auto c = io::requireKey<std::vector<double>>(plane, "coefficients", file);
    if (c.size() != 4) throw io::InputError(file, "plane.coefficients must have 4 numbers (a b c d)");
    s.plane = Eigen::Vector4d(c[0], c[1], c[2], c[3]);
    if (!s.plane.allFinite() || s.plane.head<3>().norm() < 1e-9)
      throw io::InputError(file, "plane.coefficients are not a plane (zero or non-finite normal)");
    s.has_plane = true;
  }
  const json objects = io::requireKey<json>(j, "objects", file);
  if (!objects.is_array()) throw io::InputError(file, "\"objects\" must be an array");
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const json& o = objects[k];
    const std::string where = "objects[" + std::to_string(k) + "]";
    SegmentedObject obj;
    obj.id = io::requireKey<int>(o, "id", file);
    obj.file = o.contains("file") ? io::requireKey<std::string>(o, "file", file) : std::string();
    obj.points = o.contains("points") ? io::requireKey<std::size_t>(o, "points", file) : 0;
    obj.centroid = vec3(io::requireKey<json>(o, "centroid", file), where + ".centroid", file);
    if (o.contains("principal_axes") && o.contains("principal_variances")) {
      const json& axes = o["principal_axes"];
      if (!axes.is_array() || axes.size() != 3)
        throw io::InputError(file, where + ".principal_axes must be 3 rows of 3 numbers");
      for (int a = 0; a < 3; ++a) obj.axes[a] = vec3(axes[a], where + ".principal_axes", file);
      obj.variances = vec3(o["principal_variances"], where + ".principal_variances", file);
      if (obj.variances.minCoeff() < 0) throw io::InputError(file, where + ".principal_variances must be >= 0");
      obj.has_axes = true;
    }
    if (o.contains("pixel_box") && !o["pixel_box"].is_null()) {
      const auto box = io::requireKey<std::vector<int>>(o, "pixel_box", file);
      if (box.size() != 4 || box[0] < 0 || box[1] < 0 || box[2] <= 0 || box[3] <= 0)
        throw io::InputError(file, where + ".pixel_box must be x y width height (width and height > 0)",
                             "write it as ccvfh-segment does, or leave it out");
      std::copy(box.begin(), box.end(), obj.pixel_box.begin());
    }
    for (const auto& other : s.objects)
      if (other.id == obj.id) throw io::InputError(file, where + ": object id " + std::to_string(obj.id) + " twice");
    s.objects.push_back(obj);
  }
  return s;
}

GraspFrame graspFrame(const SegmentedObject& object, const RobotModel& robot, const PlanOptions& options) {
  GraspFrame g;
  g.point_base = robot.camera_to_base * object.centroid;
  // Horizontal covariance of the points in the base frame, rebuilt from the principal axes and
  // variances: C = sum_i var_i (P R a_i)(P R a_i)^T with P the projection onto base x-y.
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  if (object.has_axes)
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d h = (robot.camera_to_base.linear() * object.axes[i]).head<2>();
      c += object.variances[i] * h * h.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c);
  const double major = std::max(0.0, eig.eigenvalues()[1]), minor = std::max(0.0, eig.eigenvalues()[0]);
  g.spread_ratio = major > 0 ? std::sqrt(minor / major) : 1.0;
  g.round = g.spread_ratio > options.round_ratio;
  double yaw;
  if (!g.round) {
    const Eigen::Vector2d narrow = eig.eigenvectors().col(0);
    yaw = std::atan2(narrow.y(), narrow.x());
  } else {
    // Across the base-to-object line; along +y of the base for an object on the base axis.
    yaw = std::atan2(g.point_base.y(), g.point_base.x()) + kPi / 2;
  }
  g.yaw = foldYaw(yaw);
  g.closing_base = Eigen::Vector3d(std::cos(g.yaw), std::sin(g.yaw), 0);
  return g;
}

Eigen::Isometry3d topDownToolPose(const Eigen::Vector3d& position, double yaw) {
  const Eigen::Vector3d z(0, 0, -1), y(std::cos(yaw), std::sin(yaw), 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = y.cross(z);
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = position;
  return t;
}

json planGrasps(const std::vector<SegmentedScene>& scenes, const std::vector<Prediction>& predictions,
                const RobotModel& robot, const PlanOptions& options, const json& inputs) {
  options.check();
  json plan;
  plan["inputs"] = inputs;
  plan["robot"] = robotToJson(robot);
  const bool needs_points = options.approach == "search" || options.grasp_point == "object-centre";
  for (const auto& s : scenes) {
    if (needs_points && !s.has_plane)
      throw io::InputError(s.segments_file, "has no support plane (\"plane\": null)",
                           "--grasp-point object-centre and --approach search stand the object on it; use "
                           "--grasp-point visible-centroid --approach paper");
    if (needs_points && !s.has_points)
      throw io::InputError(s.segments_file, "its scene points were not loaded", "internal: call loadScenePoints");
  }
  plan["settings"] = {
      {"grasp_point", options.grasp_point == "visible-centroid"
                          ? "visible centroid from segments.json (camera frame), mapped by camera_to_base"
                          : "centre of volume of the fitted whole object (revolution or box on the support plane)"},
      {"approach", options.approach == "paper"
                       ? "paper: top-down, tool z = base -z, fingers close along tool y; no width or collision check"
                       : "search: top-down and side candidates; width, swept-gripper collision, table and IK checked"},
      {"candidates",
       {{"top_down_yaws", options.candidates.top_down_yaws},
        {"side_approaches", options.candidates.side_approaches},
        {"collision_margin", options.candidates.collision_margin},
        {"table_clearance", options.candidates.table_clearance},
        {"table_band", options.candidates.table_band}}},
      {"closing_direction", "narrow horizontal axis of the object's principal axes; round objects: across the "
                            "base-to-object line; yaw folded into (-pi/2, pi/2]"},
      {"round_ratio", options.round_ratio},
      {"prefer_elbow_up", options.prefer_elbow_up},
      {"selection", "within joint limits, then elbow up (if any), then nearest (L2 joint distance) to the previous "
                    "waypoint; the first move starts from robot.home"},
      {"waypoints", {"pre_grasp", "grasp", "lift", "pre_place", "place"}},
      {"ik",
       {{"position_tolerance", options.ik.position_tolerance},
        {"rotation_tolerance", options.ik.rotation_tolerance},
        {"wrist_singular_tolerance", options.ik.wrist_singular_tolerance},
        {"duplicate_tolerance", options.ik.duplicate_tolerance},
        {"whole_turns", "each joint shifted by 2 pi k to the value in limits nearest the previous waypoint"},
        {"wrist_singularity", "q6 keeps the previous waypoint's q6"}}}};
  json warnings = json::array();
  plan["scenes"] = json::array();
  for (const auto& s : scenes) plan["scenes"].push_back(sceneJson(s, robot, warnings));

  const PredictionIndex ix = indexPredictions(predictions);
  std::vector<bool> used(predictions.size(), false);
  std::map<std::string, int> counts{{"planned", 0},       {"unreachable", 0}, {"no_place_pose", 0},
                                    {"no_prediction", 0}, {"unknown", 0},     {"too_wide", 0},
                                    {"collides", 0}};
  Joints previous = robot.home;
  std::string previous_name = "home";
  json objects = json::array();
  const Eigen::Vector3d up(0, 0, 1);
  for (const SegmentedScene& scene : scenes) {
    const SceneGeometry geometry = needs_points ? sceneGeometry(scene, robot, options.jobs) : SceneGeometry();
    auto objectId = [&scene](std::size_t k) { return scene.input_path + "#" + std::to_string(scene.objects[k].id); };
    // The objects the search plans have their candidates checked first, on `jobs` threads: the
    // checks were most of the search's time, an object's IK starts where the previous object was
    // put down, and the checks do not depend on it.
    std::vector<long> match(scene.objects.size());
    std::vector<std::string> match_how(scene.objects.size());
    std::vector<std::size_t> searched;
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const long p = findPrediction(ix, objectId(k), scene.objects[k].id, scenes.size() == 1, match_how[k]);
      match[k] = p;
      if (options.approach == "search" && p >= 0 && predictions[p].predicted != io::kUnknownLabel &&
          robot.place.count(predictions[p].predicted))
        searched.push_back(k);
    }
    std::vector<CheckedCandidates> checked(scene.objects.size());
    io::parallelFor(
        searched.size(), options.jobs,
        [&](std::size_t i) { checked[searched[i]] = checkCandidates(scene, searched[i], geometry, robot, options); },
        nullptr);
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      const SegmentedObject& object = scene.objects[k];
      json o;
      o["id"] = objectId(k);
      o["segments"] = scene.segments_file.string();
      o["object"] = object.id;
      o["file"] = object.file;
      GraspFrame g = graspFrame(object, robot, options);
      if (options.grasp_point == "object-centre") g.point_base = geometry.extents[k].centre;
      o["grasp"] = {{"point_camera", vectorJson(robot.camera_to_base.inverse() * g.point_base)},
                    {"point_base", vectorJson(g.point_base)},
                    {"closing_direction_base", vectorJson(g.closing_base)},
                    {"yaw", g.yaw},
                    {"spread_ratio", g.spread_ratio},
                    {"shape", g.round ? "round" : "elongated"}};
      const long p = match[k];
      o["matched_by"] = match_how[k];
      o["class"] = nullptr;
      o["score"] = nullptr;
      o["label"] = nullptr;
      o["waypoints"] = json::array();
      if (p < 0) {
        o["status"] = "no_prediction";
        o["reason"] = "predictions.csv has no row for this object (" + match_how[k] + ")";
      } else {
        used[p] = true;
        const Prediction& pr = predictions[p];
        o["class"] = pr.predicted;
        o["label"] = pr.label;
        if (pr.score) o["score"] = *pr.score;
        const auto place = robot.place.find(pr.predicted);
        if (pr.predicted == io::kUnknownLabel) {
          // A robot that picks what it cannot name picks the window blinds (docs/grasp.md).
          o["status"] = "unknown";
          o["reason"] = "recognised as no known object" +
                        (pr.score ? " (score " + std::to_string(*pr.score) + ")" : std::string()) + ": not planned";
        } else if (place == robot.place.end()) {
          o["status"] = "no_place_pose";
          o["reason"] = "robot.json has no place pose for class \"" + pr.predicted + "\"";
        } else {
          if (options.approach == "paper") {
            const std::vector<std::pair<std::string, Eigen::Isometry3d>> targets = {
                {"pre_grasp", topDownToolPose(g.point_base + robot.approach_offset * up, g.yaw)},
                {"grasp", topDownToolPose(g.point_base, g.yaw)},
                {"lift", topDownToolPose(g.point_base + robot.lift_offset * up, g.yaw)},
                {"pre_place", topDownToolPose(place->second.position + robot.approach_offset * up, place->second.yaw)},
                {"place", topDownToolPose(place->second.position, place->second.yaw)}};
            const Solved solved = solveWaypoints(targets, robot, previous, previous_name, options);
            o["waypoints"] = solved.waypoints;
            if (solved.failure.empty()) {
              o["status"] = "planned";
              previous = solved.last;  // the next object starts where this one was put down
              previous_name = o["id"].get<std::string>() + " place";
            } else {
              o["status"] = "unreachable";
              o["reason"] = solved.failure;
            }
          } else {
            const Solved solved =
                searchGrasp(object, checked[k], robot, options, place->second, previous, previous_name, o);
            if (o["status"] == "planned") {
              previous = solved.last;
              previous_name = o["id"].get<std::string>() + " place";
            }
          }
        }
      }
      if (!o.contains("reason")) o["reason"] = "";
      ++counts[o["status"].get<std::string>()];
      objects.push_back(std::move(o));
    }
  }
  json unmatched = json::array();
  for (std::size_t i = 0; i < predictions.size(); ++i)
    if (!used[i]) unmatched.push_back(predictions[i].id);
  if (!unmatched.empty())
    warnings.push_back(std::to_string(unmatched.size()) + " predictions match no segmented object");
  plan["objects"] = objects;
  plan["unmatched_predictions"] = unmatched;
  plan["warnings"] = warnings;
  plan["summary"] = {{"objects", objects.size()}};
  for (const auto& [k, v] : counts) plan["summary"][k] = v;
  return plan;
}

}  // namespace ccvfh::grasp
