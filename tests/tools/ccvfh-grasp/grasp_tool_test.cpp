// End-to-end runs of the real ccvfh-grasp binary on a synthetic scene whose object positions are
// known: boxes, an upright cylinder and a ball on a table, seen by a camera with a known
// camera-to-base transform; the visible surfaces are sampled, noised like a depth camera and
// reduced to segments.json the way ccvfh-segment does (centroid + principal axes).
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"
#include "io/math_constants.hpp"

namespace {

using nlohmann::json;
using ccvfh::kPi;
using ccvfh::test::runTool;
using ccvfh::test::ScratchDir;
using ccvfh::test::shellQuote;

struct Surface {
  std::vector<Eigen::Vector3d> points, normals;  // base frame
  void add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) { points.push_back(p), normals.push_back(n); }
};

Surface box(double x, double y, double yaw, double length, double width, double height) {
  Surface s;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half(length / 2, width / 2, height / 2), c(x, y, height / 2);
  const double step = 0.004;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      if (axis == 2 && sign < 0) continue;  // the bottom rests on the table
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (double a = -half[u]; a <= half[u]; a += step)
        for (double b = -half[v]; b <= half[v]; b += step) {
          Eigen::Vector3d local = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
          local[axis] = sign * half[axis];
          local[u] = a;
          local[v] = b;
          n[axis] = sign;
          s.add(c + r * local, r * n);
        }
    }
  return s;
}

Surface cylinder(double x, double y, double radius, double height) {
  Surface s;
  for (double z = 0; z <= height; z += 0.004)
    for (double t = 0; t < 2 * kPi; t += 0.004 / radius)
      s.add(Eigen::Vector3d(x + radius * std::cos(t), y + radius * std::sin(t), z),
            Eigen::Vector3d(std::cos(t), std::sin(t), 0));
  for (double rr = 0; rr <= radius; rr += 0.004)
    for (double t = 0; t < 2 * kPi; t += 0.004 / std::max(rr, 0.004))
      s.add(Eigen::Vector3d(x + rr * std::cos(t), y + rr * std::sin(t), height), Eigen::Vector3d::UnitZ());
  return s;
}

Surface sphere(double x, double y, double radius) {
  Surface s;
  const Eigen::Vector3d c(x, y, radius);
  for (double el = -kPi / 2; el <= kPi / 2; el += 0.004 / radius)
    for (double az = 0; az < 2 * kPi; az += 0.004 / (radius * std::max(0.05, std::cos(el)))) {
      const Eigen::Vector3d n(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      s.add(c + radius * n, n);
    }
  return s;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << x, z.cross(x), z;
  t.translation() = eye;
  return t;
}

struct TrueObject {
  std::string cls;
  Eigen::Vector3d visible_centroid_base;
  double narrow_yaw = 0;  // of the narrow horizontal axis; NaN-free: only used for boxes
  bool elongated = false;
};

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// Writes segments.json, predictions.csv and robot.json for the scene into `dir`.
class Scene {
 public:
  Eigen::Isometry3d camera_to_base = lookAt(Eigen::Vector3d(1.1, 0.25, 0.75), Eigen::Vector3d(0.45, 0, 0));
  std::vector<TrueObject> truth;
  json segments = {{"input", {{"path", "scene_e2e.pcd"}}}, {"objects", json::array()}};
  std::string predictions = "id,label,predicted,score\n";

  void add(const Surface& s, const std::string& cls, double narrow_yaw, bool elongated) {
    const Eigen::Vector3d eye = camera_to_base.translation();
    const Eigen::Isometry3d base_to_camera = camera_to_base.inverse();
    std::normal_distribution<double> noise(0.0, 0.002);  // ~Kinect depth noise at 1 m
    Eigen::Vector3d truth_sum = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> cam;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      if (s.normals[i].dot(eye - s.points[i]) <= 0) continue;  // faces away: not seen (convex shapes)
      truth_sum += s.points[i];
      cam.push_back(base_to_camera * s.points[i] + Eigen::Vector3d(noise(rng_), noise(rng_), noise(rng_)));
    }
    ASSERT_GT(cam.size(), 50u);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : cam) mean += p;
    mean /= cam.size();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : cam) cov += (p - mean) * (p - mean).transpose();
    cov /= cam.size();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    json axes = json::array(), vars = json::array();
    for (int i = 2; i >= 0; --i) axes.push_back(vec(eig.eigenvectors().col(i))), vars.push_back(eig.eigenvalues()[i]);
    const int id = static_cast<int>(truth.size()) + 1;
    char file[32];
    std::snprintf(file, sizeof(file), "object_%03d.pcd", id);
    segments["objects"].push_back({{"id", id}, {"file", file}, {"points", cam.size()}, {"centroid", vec(mean)},
                                   {"principal_axes", axes}, {"principal_variances", vars}});
    predictions += "scene_e2e.pcd#" + std::to_string(id) + "," + cls + "," + cls + ",0.9\n";
    truth.push_back({cls, truth_sum / static_cast<double>(cam.size()), narrow_yaw, elongated});
  }

  json robot() const {
    const Eigen::Quaterniond q(camera_to_base.linear());
    json place = json::object();
    for (const char* cls : {"cereal_box", "cup", "food_box", "ball"})
      place[cls] = {{"position", {-0.1, std::string(cls) == "cup" ? -0.45 : 0.45, 0.1}}, {"yaw", 0.0}};
    return {{"arm", {{"model", "ur5"}}},
            {"tool", {{"translation", {0, 0, 0.15}}}},
            {"camera_to_base",
             {{"translation", vec(camera_to_base.translation())}, {"quaternion", {q.x(), q.y(), q.z(), q.w()}}}},
            {"approach_offset", 0.1},
            {"lift_offset", 0.15},
            {"place", place}};
  }

  void write(const ScratchDir& dir) const {
    ccvfh::test::writeText(dir / "segments.json", segments.dump(1));
    ccvfh::test::writeText(dir / "predictions.csv", predictions);
    ccvfh::test::writeText(dir / "robot.json", robot().dump(1));
  }

 private:
  std::mt19937_64 rng_{42};
};

Scene tabletop() {
  Scene s;
  s.add(box(0.45, 0.05, 0.3, 0.20, 0.06, 0.12), "cereal_box", 0.3 + kPi / 2, true);
  s.add(cylinder(0.40, -0.20, 0.035, 0.10), "cup", 0, false);
  s.add(box(0.55, 0.22, -0.8, 0.12, 0.05, 0.05), "food_box", -0.8 + kPi / 2, true);
  s.add(sphere(0.30, 0.18, 0.04), "ball", 0, false);
  // Small, nearly square boxes: their narrow axis is not checked (the oblique side faces in view
  // tilt it by about 12 degrees); they are there for their status.
  s.add(box(-0.10, -1.00, 0.0, 0.08, 0.05, 0.05), "food_box", kPi / 2, false);  // beyond the UR5's reach
  s.add(box(0.60, -0.05, 0.0, 0.08, 0.05, 0.05), "martian", kPi / 2, false);    // class without place pose
  return s;
}

// The scenes here have no cloud: the paper's planner (visible centroid, one top-down grasp).
std::string planArgs(const ScratchDir& d, const std::string& out = "plan.json") {
  return "--approach paper --grasp-point visible-centroid --segments " + shellQuote((d / "segments.json").string()) + " --predictions " +
         shellQuote((d / "predictions.csv").string()) + " --robot " + shellQuote((d / "robot.json").string()) +
         " --output " + shellQuote((d / out).string());
}

double lineAngle(double a, double b) {  // angle between two undirected horizontal lines
  double d = std::remainder(a - b, kPi);
  return std::abs(d);
}

TEST(GraspTool, NeverPlansAnObjectRecognisedAsUnknown) {
  ScratchDir dir;
  Scene scene;
  scene.add(box(0.45, 0.05, 0.3, 0.20, 0.06, 0.12), "cereal_box", 0.3 + kPi / 2, true);
  scene.add(cylinder(0.40, -0.20, 0.035, 0.10), "unknown", 0, false);  // the window blinds, say
  scene.write(dir);
  // Even a place pose named "unknown" does not make it a class to pick.
  json robot = scene.robot();
  robot["place"]["unknown"] = {{"position", {-0.1, 0.45, 0.1}}, {"yaw", 0.0}};
  ccvfh::test::writeText(dir / "robot.json", robot.dump(1));
  const auto r = runTool("ccvfh-grasp", planArgs(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = json::parse(ccvfh::test::readText(dir / "plan.json"));
  ASSERT_EQ(plan["objects"].size(), 2u);
  EXPECT_EQ(plan["objects"][0]["status"], "planned");
  EXPECT_EQ(plan["objects"][1]["status"], "unknown");
  EXPECT_NE(plan["objects"][1]["reason"].get<std::string>().find("no known object"), std::string::npos);
  EXPECT_TRUE(plan["objects"][1]["waypoints"].empty());
  EXPECT_EQ(plan["summary"]["unknown"], 1);
  EXPECT_EQ(plan["summary"]["planned"], 1);
}

TEST(GraspTool, PlansASyntheticSceneWithinOneCentimetreAndPassesCheck) {
  ScratchDir dir;
  const Scene scene = tabletop();
  scene.write(dir);
  const auto r = runTool("ccvfh-grasp", planArgs(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json plan = json::parse(ccvfh::test::readText(dir / "plan.json"));
  ASSERT_EQ(plan["objects"].size(), scene.truth.size());
  for (std::size_t k = 0; k < scene.truth.size(); ++k) {
    const json& o = plan["objects"][k];
    const TrueObject& t = scene.truth[k];
    SCOPED_TRACE(o["id"].get<std::string>());
    EXPECT_EQ(o["class"], t.cls);
    EXPECT_EQ(o["matched_by"], "exact");
    const auto pb = o["grasp"]["point_base"].get<std::vector<double>>();
    EXPECT_LT((Eigen::Vector3d(pb[0], pb[1], pb[2]) - t.visible_centroid_base).norm(), 0.01);
    if (t.elongated) {
      EXPECT_EQ(o["grasp"]["shape"], "elongated");
      EXPECT_LT(lineAngle(o["grasp"]["yaw"].get<double>(), t.narrow_yaw), 10 * kPi / 180);
    }
    if (k == 4) {
      EXPECT_EQ(o["status"], "unreachable");
      EXPECT_NE(o["reason"].get<std::string>().find("pre_grasp"), std::string::npos);
    } else if (k == 5) {
      EXPECT_EQ(o["status"], "no_place_pose");
    } else {
      ASSERT_EQ(o["status"], "planned") << o["reason"];
      ASSERT_EQ(o["waypoints"].size(), 5u);
      for (const json& w : o["waypoints"]) {
        EXPECT_FALSE(w["solutions"].empty());
        EXPECT_TRUE(w["joints"].is_array());
        EXPECT_FALSE(w["rule"].get<std::string>().empty());
      }
      const auto grasp_pos = o["waypoints"][1]["tool_position_base"].get<std::vector<double>>();
      EXPECT_NEAR(grasp_pos[2], pb[2], 1e-12);
    }
  }
  EXPECT_EQ(plan["summary"]["planned"], 4);
  EXPECT_EQ(plan["summary"]["unreachable"], 1);
  EXPECT_EQ(plan["summary"]["no_place_pose"], 1);
  // The table seen through camera_to_base is level: no warning.
  EXPECT_TRUE(plan["warnings"].empty()) << plan["warnings"].dump();

  const auto check = runTool("ccvfh-grasp", "--check " + shellQuote((dir / "plan.json").string()) + " --robot " +
                                                shellQuote((dir / "robot.json").string()));
  EXPECT_EQ(check.exit_code, 0) << check.err;

  // Byte-identical on a second run.
  ASSERT_EQ(runTool("ccvfh-grasp", planArgs(dir, "plan2.json")).exit_code, 0);
  EXPECT_EQ(ccvfh::test::readText(dir / "plan.json"), ccvfh::test::readText(dir / "plan2.json"));
}

// The objects of a segmented organised scene are found at their pixels (segments.json pixel_box),
// any other object cloud by its coordinates: both give the same plan, and so does any --jobs.
TEST(GraspTool, ThePlanIsTheSameForAnyJobsAndWithoutPixelBoxes) {
  ScratchDir dir;
  const auto d = [&](const std::string& name) { return shellQuote((dir / name).string()); };
  ASSERT_EQ(runTool("ccvfh-synth", "-q scenes --count 1 --seed 3 --output " + d("scenes")).exit_code, 0);
  ASSERT_EQ(runTool("ccvfh-segment", "-q " + d("scenes/scene_000.pcd") + " --output " + d("seg")).exit_code, 0);
  ASSERT_EQ(runTool("ccvfh-grasp", "-q --print-robot ur5 --output " + d("base.json")).exit_code, 0);
  ASSERT_EQ(runTool("ccvfh-dataset", "-q robot-for-plane " + d("seg/segments.json") + " --robot " + d("base.json") +
                                         " --output " + d("robot.json")).exit_code, 0);
  json seg = json::parse(ccvfh::test::readText(dir / "seg/segments.json"));
  ASSERT_GE(seg["objects"].size(), 2u);
  std::string predictions = "id,label,predicted,score\n";
  for (json& o : seg["objects"]) {
    ASSERT_TRUE(o["pixel_box"].is_array()) << o.dump();
    predictions += seg["input"]["path"].get<std::string>() + "#" + std::to_string(o["id"].get<int>()) + ",,ball,1\n";
    o.erase("pixel_box");
  }
  ccvfh::test::writeText(dir / "predictions.csv", predictions);
  ccvfh::test::writeText(dir / "seg/no-boxes.json", seg.dump(1));
  auto plan = [&](const std::string& segments, const std::string& jobs) {
    const std::string out = "plan-" + jobs + ".json";
    const auto r = runTool("ccvfh-grasp", "-q --jobs " + jobs + " --segments " + d(segments) + " --predictions " +
                                              d("predictions.csv") + " --robot " + d("robot.json") + " --output " + d(out));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(ccvfh::test::readText(dir / out));
  };
  const json one = plan("seg/segments.json", "1"), two = plan("seg/segments.json", "2");
  EXPECT_EQ(one.dump(), two.dump());
  EXPECT_GT(one["summary"]["planned"].get<int>(), 0) << one["summary"].dump();
  json with = one["objects"], without = plan("seg/no-boxes.json", "0")["objects"];
  for (json* objects : {&with, &without})
    for (json& o : *objects) o.erase("segments");  // the segments.json path
  EXPECT_EQ(with.dump(), without.dump()) << "the objects' plans differ with and without pixel boxes";
}

// PCD text of points (camera frame); the same text for the scene and an object gives the same floats.
std::string pcdText(const std::vector<Eigen::Vector3d>& points) {
  std::string s = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                  std::to_string(points.size()) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
                  std::to_string(points.size()) + "\nDATA ascii\n";
  char buf[96];
  for (const auto& p : points) {
    std::snprintf(buf, sizeof buf, "%.7g %.7g %.7g\n", p.x(), p.y(), p.z());
    s += buf;
  }
  return s;
}

TEST(GraspTool, SearchPlannerReadsTheCloudAndCheckFindsACollisionInTheGrippersPath) {
  ScratchDir dir;
  Scene scene;
  const Eigen::Isometry3d to_camera = scene.camera_to_base.inverse();
  // A cup-sized cylinder and a box beside it, on a table; all seen, in the camera frame.
  std::vector<Eigen::Vector3d> cyl, other, table;
  for (const auto& p : cylinder(0.45, 0.0, 0.035, 0.09).points) cyl.push_back(to_camera * p);
  for (const auto& p : box(0.45, -0.15, 0.0, 0.08, 0.08, 0.10).points) other.push_back(to_camera * p);
  for (double x = 0.2; x <= 0.7; x += 0.01)
    for (double y = -0.3; y <= 0.3; y += 0.01) table.push_back(to_camera * Eigen::Vector3d(x, y, 0));
  std::vector<Eigen::Vector3d> all = cyl;
  all.insert(all.end(), other.begin(), other.end());
  all.insert(all.end(), table.begin(), table.end());
  ccvfh::test::writeText(dir / "scene.pcd", pcdText(all));
  ccvfh::test::writeText(dir / "object_001.pcd", pcdText(cyl));
  ccvfh::test::writeText(dir / "object_002.pcd", pcdText(other));
  const Eigen::Vector3d n = to_camera.linear() * Eigen::Vector3d::UnitZ();
  const double d = -n.dot(to_camera.translation());
  json seg = {{"input", {{"path", (dir / "scene.pcd").string()}}},
              {"plane", {{"coefficients", {n.x(), n.y(), n.z(), d}}}},
              {"objects", json::array()}};
  for (int id : {1, 2}) {
    const auto& pts = id == 1 ? cyl : other;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : pts) c += p;
    seg["objects"].push_back({{"id", id}, {"file", "object_00" + std::to_string(id) + ".pcd"},
                              {"centroid", vec(c / static_cast<double>(pts.size()))}});
  }
  scene.segments = seg;
  scene.predictions = "id,label,predicted,score\n" + (dir / "scene.pcd").string() + "#1,cup,cup,1\n" +
                      (dir / "scene.pcd").string() + "#2,food_box,food_box,1\n";
  scene.write(dir);
  const std::string plan_args = "--segments " + shellQuote((dir / "segments.json").string()) + " --predictions " +
                                shellQuote((dir / "predictions.csv").string()) + " --robot " +
                                shellQuote((dir / "robot.json").string()) + " --output " +
                                shellQuote((dir / "plan.json").string());
  const auto r = runTool("ccvfh-grasp", plan_args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json plan = json::parse(ccvfh::test::readText(dir / "plan.json"));
  const json& o = plan["objects"][0];
  ASSERT_EQ(o["status"], "planned") << o.dump(1);
  // The cup's centre, not its visible skin: within 5 mm of its axis at its mid-height.
  const auto pb = o["grasp"]["point_base"].get<std::vector<double>>();
  EXPECT_LT((Eigen::Vector3d(pb[0], pb[1], pb[2]) - Eigen::Vector3d(0.45, 0.0, 0.045)).norm(), 0.005);
  const std::string check = "--check " + shellQuote((dir / "plan.json").string()) + " --robot " +
                            shellQuote((dir / "robot.json").string());
  const auto ok = runTool("ccvfh-grasp", check);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.err.find("2 grasps pass the collision re-check"), std::string::npos) << ok.err;

  // A point inside a finger at the chosen grasp (something the camera saw later): --check fails.
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  const json& w = o["waypoints"][1];
  ASSERT_EQ(w["name"], "grasp");
  for (int i = 0; i < 3; ++i) {
    g.translation()[i] = w["tool_position_base"][i].get<double>();
    for (int j = 0; j < 3; ++j) g.linear()(i, j) = w["tool_rotation_base"][i][j].get<double>();
  }
  const double opening = o["grasp"]["opening"].get<double>();
  all.push_back(to_camera * (g * Eigen::Vector3d(0, opening / 2 + 0.006, 0)));
  ccvfh::test::writeText(dir / "scene2.pcd", pcdText(all));
  plan["scenes"][0]["cloud"] = (dir / "scene2.pcd").string();
  ccvfh::test::writeText(dir / "plan2.json", plan.dump());
  const auto bad = runTool("ccvfh-grasp", "--check " + shellQuote((dir / "plan2.json").string()) + " --robot " +
                                              shellQuote((dir / "robot.json").string()));
  EXPECT_EQ(bad.exit_code, 3) << bad.err;
  EXPECT_NE(bad.err.find("collision check: collides"), std::string::npos) << bad.err;
}

TEST(GraspTool, CheckFailsWithAListWhenAWaypointIsWrong) {
  ScratchDir dir;
  tabletop().write(dir);
  ASSERT_EQ(runTool("ccvfh-grasp", planArgs(dir)).exit_code, 0);
  json plan = json::parse(ccvfh::test::readText(dir / "plan.json"));
  plan["objects"][0]["waypoints"][1]["joints"][2] = plan["objects"][0]["waypoints"][1]["joints"][2].get<double>() + 0.01;
  plan["objects"][1]["waypoints"][0]["joints"][0] = 9.0;  // beyond the +-2 pi limits
  ccvfh::test::writeText(dir / "bad.json", plan.dump());
  const auto r = runTool("ccvfh-grasp", "--check " + shellQuote((dir / "bad.json").string()) + " --robot " +
                                            shellQuote((dir / "robot.json").string()));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("scene_e2e.pcd#1 grasp: forward kinematics puts the tool"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scene_e2e.pcd#2 pre_grasp: joint 1 = 9 rad is outside the limits"), std::string::npos) << r.err;

  // A plan checked against a robot with another camera calibration fails too.
  json robot = json::parse(ccvfh::test::readText(dir / "robot.json"));
  robot["camera_to_base"]["translation"][0] = 1.2;
  ccvfh::test::writeText(dir / "robot2.json", robot.dump());
  const auto r2 = runTool("ccvfh-grasp", "--check " + shellQuote((dir / "plan.json").string()) + " --robot " +
                                             shellQuote((dir / "robot2.json").string()));
  EXPECT_EQ(r2.exit_code, 3);
  EXPECT_NE(r2.err.find("another robot.json"), std::string::npos) << r2.err;
}

TEST(GraspTool, JoinsPredictionsByNormalisedPathOrIdSuffix) {
  ScratchDir dir;
  Scene scene = tabletop();
  scene.predictions = "id,label,predicted,score\n./scene_e2e.pcd#1,,cereal_box,0.5\nother/dir/scene.pcd#2,,cup,\n";
  scene.write(dir);
  ASSERT_EQ(runTool("ccvfh-grasp", planArgs(dir)).exit_code, 0);
  const json plan = json::parse(ccvfh::test::readText(dir / "plan.json"));
  EXPECT_EQ(plan["objects"][0]["matched_by"], "normalised path");
  EXPECT_EQ(plan["objects"][1]["matched_by"], "#id suffix");
  EXPECT_EQ(plan["objects"][1]["score"], nullptr);
  EXPECT_EQ(plan["objects"][2]["status"], "no_prediction");
}

TEST(GraspTool, PrintRobotWritesAUsableRobotForEveryPaperClass) {
  ScratchDir dir;
  const auto r = runTool("ccvfh-grasp", "--print-robot ur5 --output " + shellQuote((dir / "robot.json").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json robot = json::parse(ccvfh::test::readText(dir / "robot.json"));
  for (const char* cls : {"apple", "tomato", "lime", "orange", "cereal_box", "food_box", "bottle0", "cup", "ball",
                          "others"})
    EXPECT_TRUE(robot["place"].contains(cls)) << cls;
  EXPECT_EQ(robot["gripper"]["model"], "robotiq-2f-140");
  EXPECT_EQ(robot["gripper"]["max_opening"], 0.14);
  EXPECT_EQ(runTool("ccvfh-grasp", "--print-robot ur7").exit_code, 2);
  // Every place pose of the default robot is reachable: plan one object per class.
  Scene scene;
  scene.camera_to_base.matrix();
  json segments = {{"input", {{"path", "s.pcd"}}}, {"objects", json::array()}};
  std::string predictions = "id,label,predicted,score\n";
  int id = 0;
  const Eigen::Isometry3d base_to_camera = [&] {
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m(i, j) = robot["camera_to_base"]["matrix"][i][j].get<double>();
    return Eigen::Isometry3d(m).inverse();
  }();
  for (const auto& item : robot["place"].items()) {
    ++id;
    const Eigen::Vector3d c = base_to_camera * Eigen::Vector3d(0.35 + 0.02 * id, -0.15 + 0.03 * id, 0.04);
    segments["objects"].push_back({{"id", id}, {"centroid", vec(c)}});
    predictions += "s.pcd#" + std::to_string(id) + ",," + item.key() + ",1\n";
  }
  ccvfh::test::writeText(dir / "segments.json", segments.dump());
  ccvfh::test::writeText(dir / "predictions.csv", predictions);
  ASSERT_EQ(runTool("ccvfh-grasp", planArgs(dir)).exit_code, 0);
  const json plan = json::parse(ccvfh::test::readText(dir / "plan.json"));
  EXPECT_EQ(plan["summary"]["planned"], 10) << plan["objects"].dump(1);
  EXPECT_EQ(runTool("ccvfh-grasp", "--check " + shellQuote((dir / "plan.json").string()) + " --robot " +
                                       shellQuote((dir / "robot.json").string()))
                .exit_code,
            0);
}

struct BadInput {
  const char* name;
  std::string file;     // robot.json, predictions.csv or segments.json
  std::string content;
  std::string message;  // expected in the one error line
};

// Keeps ctest's test names readable (gtest would print the struct's bytes).
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class GraspBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(GraspBadInput, OneLineExitTwoAndNoOutput) {
  ScratchDir dir;
  tabletop().write(dir);
  ccvfh::test::writeText(dir / GetParam().file, GetParam().content);
  const auto r = runTool("ccvfh-grasp", planArgs(dir));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(GetParam().file), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "plan.json"));
}

const std::string kCam = R"("camera_to_base": {"translation": [1, 0, 0.7], "rpy": [0, 2.3, 3.14159]})";
const std::string kPlace = R"("place": {"cup": {"position": [0, 0.4, 0.1]}})";

INSTANTIATE_TEST_SUITE_P(
    Cases, GraspBadInput,
    ::testing::Values(
        BadInput{"MissingCamera", "robot.json", R"({"arm": {"model": "ur5"}, )" + kPlace + "}", "camera_to_base"},
        BadInput{"MissingArm", "robot.json", "{" + kCam + ", " + kPlace + "}", "missing key \"arm\""},
        BadInput{"UnknownModel", "robot.json", R"({"arm": {"model": "ur6"}, )" + kCam + ", " + kPlace + "}",
                 "unknown arm model"},
        BadInput{"InvertedLimits", "robot.json",
                 R"({"arm": {"model": "ur5"}, "joint_limits": {"lower": [1,-6,-6,-6,-6,-6], "upper": [-1,6,6,6,6,6]}, )" +
                     kCam + ", " + kPlace + "}",
                 "must be greater than lower[0]"},
        BadInput{"NotANumber", "robot.json",
                 R"({"arm": {"model": "ur5"}, "approach_offset": "nan", )" + kCam + ", " + kPlace + "}",
                 "approach_offset must be a number"},
        BadInput{"HugeLength", "robot.json",
                 R"({"arm": {"dh": {"d1": 1e300, "a2": -0.4, "a3": -0.4, "d4": 0.1, "d5": 0.1, "d6": 0.1}}, )" +
                     kCam + ", " + kPlace + "}",
                 "arm.dh.d1 is over 10 m"},
        BadInput{"NegativeOffset", "robot.json",
                 R"({"arm": {"model": "ur5"}, "lift_offset": -0.1, )" + kCam + ", " + kPlace + "}",
                 "lift_offset must be within"},
        BadInput{"MissingDhKey", "robot.json",
                 R"({"arm": {"dh": {"d1": 0.1, "a2": -0.4, "a3": -0.4, "d4": 0.1, "d5": 0.1}}, )" + kCam + ", " +
                     kPlace + "}",
                 "missing key \"d6\""},
        BadInput{"NonOrthonormal", "robot.json",
                 R"({"arm": {"model": "ur5"}, "camera_to_base": {"matrix": [[1,0.1,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}, )" +
                     kPlace + "}",
                 "is not a rotation"},
        BadInput{"Reflection", "robot.json",
                 R"({"arm": {"model": "ur5"}, "camera_to_base": {"matrix": [[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}, )" +
                     kPlace + "}",
                 "reflection"},
        BadInput{"BadQuaternion", "robot.json",
                 R"({"arm": {"model": "ur5"}, "camera_to_base": {"translation": [0,0,1], "quaternion": [0,0,0,2]}, )" +
                     kPlace + "}",
                 "unit norm"},
        BadInput{"TypoKey", "robot.json", R"({"arm": {"model": "ur5"}, "lift_ofset": 0.1, )" + kCam + ", " + kPlace + "}",
                 "unknown key \"lift_ofset\""},
        BadInput{"NotJson", "robot.json", "{\"arm\": ", "not valid JSON"},
        BadInput{"UnknownGripper", "robot.json",
                 R"({"arm": {"model": "ur5"}, "gripper": {"model": "robotiq-3f"}, )" + kCam + ", " + kPlace + "}",
                 "unknown gripper model"},
        BadInput{"NegativeOpening", "robot.json",
                 R"({"arm": {"model": "ur5"}, "gripper": {"max_opening": -0.1}, )" + kCam + ", " + kPlace + "}",
                 "gripper.max_opening"},
        BadInput{"GripperTypo", "robot.json",
                 R"({"arm": {"model": "ur5"}, "gripper": {"finger": {"lenght": 0.05}}, )" + kCam + ", " + kPlace + "}",
                 "unknown key \"lenght\" in gripper.finger"},
        BadInput{"PalmNotAVector", "robot.json",
                 R"({"arm": {"model": "ur5"}, "gripper": {"palm": [0.1, 0.2]}, )" + kCam + ", " + kPlace + "}",
                 "gripper.palm must be an array of 3 numbers"},
        BadInput{"PredictionsHeader", "predictions.csv", "id,class\nscene_e2e.pcd#1,cup\n", "header"},
        BadInput{"PredictionsRagged", "predictions.csv", "id,label,predicted,score\nscene_e2e.pcd#1,cup\n",
                 "line 2: 2 cells"},
        BadInput{"PredictionsScore", "predictions.csv", "id,label,predicted,score\nscene_e2e.pcd#1,,cup,high\n",
                 "line 2: score \"high\""},
        BadInput{"PredictionsEmpty", "predictions.csv", "", "is empty"},
        BadInput{"SegmentsNoObjects", "segments.json", R"({"input": {"path": "x.pcd"}})", "missing key \"objects\""},
        BadInput{"SegmentsBadCentroid", "segments.json",
                 R"({"input": {"path": "x.pcd"}, "objects": [{"id": 1, "centroid": [0, 1]}]})", "centroid"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
