#pragma once
// Pick-and-place planning. "paper" (seed paper, section II.C): the grasp point is the visible
// centroid, the gripper comes straight down and closes across the object's narrow horizontal
// axis. "search": the grasp point is the whole object's centre (object_extent.hpp), and the
// first of several top-down and side candidates whose fingers fit, whose swept gripper touches
// no other scene point nor the table, and whose waypoints all have IK is taken. Then lift and
// place at the class's place pose. For each waypoint every IK solution is kept in plan.json next
// to the chosen one and the rule that chose it. Formats: docs/grasp.md.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "grasp/grasp_candidates.hpp"
#include "grasp/kinematics.hpp"
#include "grasp/predictions.hpp"
#include "grasp/robot_model.hpp"

namespace ccvfh::grasp {

struct PlanOptions {
  // Ratio of the minor to the major horizontal standard deviation of an object's points above
  // which it counts as round (ball, upright cylinder): its closing direction is then taken
  // across the line from the base to the object, since its own narrow axis is noise.
  double round_ratio = 0.8;
  // Prefer elbow-up solutions (the arm stays above the table); off: only nearest-to-previous.
  bool prefer_elbow_up = true;
  IkOptions ik;  // ik.reference is set per waypoint (the previous waypoint's joints)
  std::string grasp_point = "object-centre";  // or "visible-centroid" (the paper's)
  std::string approach = "search";            // or "paper": one top-down yaw, no width or collision check
  CandidateOptions candidates;
  // Threads fitting the objects' shapes and checking their candidates (0: all cores); the plan
  // does not depend on it.
  int jobs = 0;
  void check() const;
};

// One object of a segments.json (ccvfh-segment), camera optical frame.
struct SegmentedObject {
  int id = 0;
  std::string file;
  std::size_t points = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 3> axes{};        // unit rows, descending variance
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();
  bool has_axes = false;
  // x, y, width, height of an object cut from an organised scene (its cloud is that crop);
  // width 0 when segments.json gives none.
  std::array<int, 4> pixel_box{};
  std::vector<Eigen::Vector3d> cloud_points;    // its cloud (loadScenePoints), camera frame
};

struct SegmentedScene {
  std::filesystem::path segments_file;
  std::string input_path;                       // segments.json input.path, as given to ccvfh-segment
  bool has_plane = false;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // a b c d, normal towards the camera
  std::vector<SegmentedObject> objects;
  std::string depth_image;                      // segments.json input.depth_image (RGB-D input)
  nlohmann::json camera;                        // segments.json input.camera (its intrinsics), or null
  // loadScenePoints: the scene cloud's finite points (camera frame) and, per point, the id of
  // the object whose cloud holds it (0: none). The points keep the cloud's floats, which convert
  // to double exactly where they are used: a frame's 300k points are 3 MB less of fresh pages.
  std::string cloud;
  bool has_points = false;
  std::vector<Eigen::Vector3f> scene_points;
  std::vector<int> owner;
};

// Reads the fields of segments.json that planning needs; InputError on anything malformed.
SegmentedScene readSegments(const std::filesystem::path& segments_json);

// Reads the scene cloud (`cloud`, or else segments.json input.path: as given, then beside
// segments.json) and every object's cloud (its "file", beside segments.json). InputError when
// one is missing or the object points are not points of the scene.
void loadScenePoints(SegmentedScene& scene, const std::string& cloud = "");

// The fitted whole object of each of the scene's objects (same order), in the base frame.
// What the checks of every object of a scene share, in the base frame, computed once per scene:
// each object's fitted whole object (same order as scene.objects), the scene's points, and each
// fitted solid sampled every 5 mm. The objects are fitted on `jobs` threads (0: all cores); the
// result does not depend on it.
struct SceneGeometry {
  std::vector<ObjectExtent> extents;
  // The scene's points are taken to the base frame (the robot's camera_to_base), and their
  // heights above the support plane along `up` measured (as ObjectExtent::heightOf does), as each
  // object's obstacles are gathered: stored for the whole frame, they were 10 MB of fresh pages,
  // whose zeroing had cost more than the arithmetic.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double offset = 0;  // the height of a base-frame point q is up . q + offset
  std::vector<std::vector<Eigen::Vector3d>> solid_samples;
};
SceneGeometry sceneGeometry(const SegmentedScene& scene, const RobotModel& robot, int jobs = 0);

// The geometry the candidate checks see for scene.objects[k], in the base frame: its points, the
// other points of the scene and the other objects' fitted solids, the support plane. The grasp
// point is the extent's centre or the visible centroid, as options.grasp_point says.
GraspScene graspScene(const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                      const RobotModel& robot, const PlanOptions& options);
// The same in two steps: graspTarget without the obstacles, which addObstacles then gathers
// (the search gathers them only for an object that some candidate's fingers fit).
GraspScene graspTarget(const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                       const RobotModel& robot, const PlanOptions& options);
void addObstacles(GraspScene& g, const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                  const RobotModel& robot, const PlanOptions& options);

// Top-down grasp of one object in the base frame.
struct GraspFrame {
  Eigen::Vector3d point_base = Eigen::Vector3d::Zero();
  Eigen::Vector3d closing_base = Eigen::Vector3d::UnitY();  // horizontal unit vector (tool y)
  double yaw = 0;              // of closing_base about base +z, in (-pi/2, pi/2]
  double spread_ratio = 1;     // minor / major horizontal standard deviation
  bool round = false;
};
GraspFrame graspFrame(const SegmentedObject& object, const RobotModel& robot, const PlanOptions& options);

// Tool pose at `position` pointing straight down (tool z = base -z) with the fingers closing
// along (cos yaw, sin yaw, 0) (tool y).
Eigen::Isometry3d topDownToolPose(const Eigen::Vector3d& position, double yaw);

// The whole plan.json document. `inputs` is recorded as given (file names).
nlohmann::json planGrasps(const std::vector<SegmentedScene>& scenes, const std::vector<Prediction>& predictions,
                          const RobotModel& robot, const PlanOptions& options, const nlohmann::json& inputs);

}  // namespace ccvfh::grasp
