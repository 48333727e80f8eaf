// The whole-object centre, the candidate checks (width, swept gripper, table) and the search
// planner's choice, on hand-made scenes with known geometry (base frame = camera frame, table z = 0).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "grasp/grasp_candidates.hpp"
#include "grasp/object_extent.hpp"
#include "grasp/planner.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::grasp {
namespace {

using nlohmann::json;

// Surface points of an upright box (no bottom) centred at (x, y) on the table, those facing `eye`.
std::vector<Eigen::Vector3d> boxPoints(double x, double y, Eigen::Vector3d size, const Eigen::Vector3d& eye,
                                       double step = 0.003) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d c(x, y, size.z() / 2), h = size / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      if (axis == 2 && sign < 0) continue;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      for (double a = -h[u]; a <= h[u] + 1e-9; a += step)
        for (double b = -h[v]; b <= h[v] + 1e-9; b += step) {
          Eigen::Vector3d p = c;
          p[axis] += sign * h[axis], p[u] += a, p[v] += b;
          if (n.dot(eye - p) > 0) out.push_back(p);
        }
    }
  return out;
}

std::vector<Eigen::Vector3d> cylinderPoints(double x, double y, double r, double height, const Eigen::Vector3d& eye) {
  std::vector<Eigen::Vector3d> out;
  for (double z = 0; z <= height; z += 0.003)
    for (double t = 0; t < 2 * kPi; t += 0.003 / r) {
      const Eigen::Vector3d n(std::cos(t), std::sin(t), 0), p(x + r * n.x(), y + r * n.y(), z);
      if (n.dot(eye - p) > 0) out.push_back(p);
    }
  for (double rr = 0; rr <= r; rr += 0.003)
    for (double t = 0; t < 2 * kPi; t += 0.003 / std::max(rr, 0.003)) out.emplace_back(x + rr * std::cos(t), y + rr * std::sin(t), height);
  return out;
}

std::vector<Eigen::Vector3d> spherePoints(double x, double y, double r, const Eigen::Vector3d& eye) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d c(x, y, r);
  for (double el = -kPi / 2; el <= kPi / 2; el += 0.003 / r)
    for (double az = 0; az < 2 * kPi; az += 0.003 / (r * std::max(0.05, std::cos(el)))) {
      const Eigen::Vector3d n(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      if (n.dot(eye - (c + r * n)) > 0) out.push_back(c + r * n);
    }
  return out;
}

void addNoise(std::vector<Eigen::Vector3d>& p, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  for (auto& q : p) q += Eigen::Vector3d(n(rng), n(rng), n(rng));
}

const Eigen::Vector4d kTable(0, 0, 1, 0);
const Eigen::Vector3d kEye(1.2, 0.3, 0.7);

TEST(ObjectExtent, FindsTheHiddenCentreOfACylinderASphereAndABox) {
  auto cyl = cylinderPoints(0.5, 0.1, 0.033, 0.2, kEye);
  addNoise(cyl, 0.0015, 1);
  const ObjectExtent c = estimateObjectExtent(cyl, kTable);
  EXPECT_EQ(c.shape, "revolution");
  EXPECT_LT((c.centre - Eigen::Vector3d(0.5, 0.1, 0.1)).norm(), 0.004) << c.centre.transpose();
  EXPECT_NEAR(c.halfWidth(Eigen::Vector3d::UnitX(), 0.05, 0.1), 0.033, 0.003);
  // The visible centroid is far off: what the paper's grasp point misses by.
  EXPECT_GT((c.visible_centroid - Eigen::Vector3d(0.5, 0.1, 0.1)).norm(), 0.015);

  auto ball = spherePoints(0.45, -0.1, 0.045, kEye);
  addNoise(ball, 0.0015, 2);
  const ObjectExtent s = estimateObjectExtent(ball, kTable);
  EXPECT_EQ(s.shape, "revolution");
  EXPECT_LT((s.centre - Eigen::Vector3d(0.45, -0.1, 0.045)).norm(), 0.005) << s.centre.transpose();

  auto box = boxPoints(0.55, 0.0, Eigen::Vector3d(0.08, 0.05, 0.1), kEye);
  addNoise(box, 0.0015, 3);
  const ObjectExtent b = estimateObjectExtent(box, kTable);
  EXPECT_EQ(b.shape, "box");
  EXPECT_LT((b.centre - Eigen::Vector3d(0.55, 0.0, 0.05)).norm(), 0.004) << b.centre.transpose();
  // Depth noise at the silhouette can only widen it (a wider opening), never narrow it.
  EXPECT_NEAR(2 * b.halfWidth(Eigen::Vector3d::UnitY(), 0.02, 0.08), 0.053, 0.004);
}

// A scene in memory: each object's points, one segmented object per entry; camera = base.
struct Built {
  SegmentedScene scene;
  RobotModel robot = defaultRobot("ur5");
};

Built build(const std::vector<std::vector<Eigen::Vector3d>>& objects) {
  Built b;
  b.robot.camera_to_base = Eigen::Isometry3d::Identity();
  b.robot.place["box"] = PlacePose{Eigen::Vector3d(0.1, 0.45, 0.1), 0};
  b.scene.segments_file = "segments.json";
  b.scene.input_path = "scene.pcd";
  b.scene.has_plane = true;
  b.scene.plane = kTable;
  b.scene.has_points = true;
  b.scene.cloud = "scene.pcd";
  for (std::size_t k = 0; k < objects.size(); ++k) {
    SegmentedObject o;
    o.id = static_cast<int>(k) + 1;
    o.cloud_points = objects[k];
    o.points = objects[k].size();
    for (const auto& p : objects[k]) o.centroid += p;
    o.centroid /= static_cast<double>(objects[k].size());
    b.scene.objects.push_back(o);
    for (const auto& p : objects[k]) b.scene.scene_points.push_back(p.cast<float>()), b.scene.owner.push_back(o.id);
  }
  // The table itself, around the objects.
  for (double x = 0.2; x <= 0.8; x += 0.01)
    for (double y = -0.3; y <= 0.3; y += 0.01) b.scene.scene_points.emplace_back(Eigen::Vector3d(x, y, 0.001).cast<float>()), b.scene.owner.push_back(0);
  return b;
}

json planFirst(const Built& b, std::size_t objects_planned = 1) {
  std::vector<Prediction> preds;
  for (std::size_t k = 0; k < objects_planned; ++k) {
    Prediction p;
    p.id = "scene.pcd#" + std::to_string(k + 1);
    p.label = p.predicted = "box";
    preds.push_back(p);
  }
  return planGrasps({b.scene}, preds, b.robot, PlanOptions{}, json::object());
}

TEST(GraspSearch, ABoxBetweenTwoNeighboursIsTakenByItsOnlyFreeApproach) {
  // A 4 x 7 x 8 cm box between two low walls 2 cm from its long faces: closing across its narrow
  // side (the first choice) puts a finger in a wall, every side approach sweeps the palm through
  // one; only the top-down grasp closing along its long side is free.
  const auto target = boxPoints(0.5, 0.0, Eigen::Vector3d(0.04, 0.07, 0.08), kEye);
  const auto wall1 = boxPoints(0.5 - 0.02 - 0.02 - 0.01, 0.0, Eigen::Vector3d(0.02, 0.2, 0.06), kEye);
  const auto wall2 = boxPoints(0.5 + 0.02 + 0.02 + 0.01, 0.0, Eigen::Vector3d(0.02, 0.2, 0.06), kEye);
  // The walls are seen from everywhere (a second camera): their far faces too.
  auto walls1 = boxPoints(0.45, 0.0, Eigen::Vector3d(0.02, 0.2, 0.06), Eigen::Vector3d(-1, 0, 1));
  auto walls2 = boxPoints(0.55, 0.0, Eigen::Vector3d(0.02, 0.2, 0.06), Eigen::Vector3d(-1, 0, 1));
  std::vector<Eigen::Vector3d> w1 = wall1, w2 = wall2;
  w1.insert(w1.end(), walls1.begin(), walls1.end());
  w2.insert(w2.end(), walls2.begin(), walls2.end());
  const Built b = build({target, w1, w2});
  const json plan = planFirst(b);
  const json& o = plan["objects"][0];
  ASSERT_EQ(o["status"], "planned") << o["reason"];
  const json& cands = o["grasp"]["candidates"];
  const int chosen = o["grasp"]["chosen"].get<int>();
  int free = 0;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    SCOPED_TRACE(cands[i].dump());
    if (cands[i]["status"] == "ok") ++free;
    // Top-down into a wall; from the side into a wall, or (the palm) into the table.
    else EXPECT_TRUE(cands[i]["status"] == "collides" || (cands[i]["approach"] == "side" && cands[i]["status"] == "below_table"));
  }
  EXPECT_EQ(free, 1);
  EXPECT_EQ(cands[static_cast<std::size_t>(chosen)]["status"], "ok");
  EXPECT_EQ(o["grasp"]["approach"], "top_down");
  const auto closing = o["grasp"]["closing_direction_base"].get<std::vector<double>>();
  EXPECT_GT(std::abs(closing[1]), 0.99);  // along the box's long side (base y)
  EXPECT_NEAR(o["grasp"]["width"].get<double>(), 0.07, 0.005);
  // Without the walls the narrow side is taken first.
  const json alone = planFirst(build({target}));
  ASSERT_EQ(alone["objects"][0]["status"], "planned");
  EXPECT_GT(std::abs(alone["objects"][0]["grasp"]["closing_direction_base"][0].get<double>()), 0.99);
}

TEST(GraspSearch, AnObjectWiderThanTheOpeningIsSkippedAsTooWide) {
  const Built b = build({boxPoints(0.5, 0.0, Eigen::Vector3d(0.16, 0.16, 0.08), kEye)});
  const json plan = planFirst(b);
  const json& o = plan["objects"][0];
  EXPECT_EQ(o["status"], "too_wide");
  EXPECT_NE(o["reason"].get<std::string>().find("opens 0.140 m"), std::string::npos) << o["reason"];
  for (const json& c : o["grasp"]["candidates"]) EXPECT_EQ(c["status"], "too_wide");
  EXPECT_TRUE(o["waypoints"].empty());
  EXPECT_EQ(plan["summary"]["too_wide"], 1);
  // A gripper that opens wide enough takes it.
  Built wide = b;
  wide.robot.gripper.max_opening = 0.25;
  wide.robot.gripper.palm.y() = 0.3;
  EXPECT_EQ(planFirst(wide)["objects"][0]["status"], "planned");
}

TEST(GraspSearch, ACandidateThatWouldReachIntoTheTableIsRejected) {
  // A 2.5 cm high box: with the tool centre point at its centre the fingertips would end 0.25 cm
  // under the table top, and a side approach puts the finger's lower edge under it too.
  GraspScene s;
  s.target = boxPoints(0.5, 0.0, Eigen::Vector3d(0.05, 0.05, 0.025), kEye);
  s.extent = estimateObjectExtent(s.target, kTable);
  s.grasp_point = s.extent.centre;
  const Gripper g;
  CandidateOptions opt;
  auto cands = graspCandidates(s.grasp_point, Eigen::Vector3d::Zero(), s, opt);
  ASSERT_FALSE(cands.empty());
  for (auto& c : cands) {
    checkCandidate(c, s, g, 0.1, opt);
    EXPECT_EQ(c.status, "below_table") << c.approach << " " << c.yaw << " " << c.detail;
  }
  // The same box 5 cm high clears it from above.
  s.target = boxPoints(0.5, 0.0, Eigen::Vector3d(0.05, 0.05, 0.05), kEye);
  s.extent = estimateObjectExtent(s.target, kTable);
  s.grasp_point = s.extent.centre;
  cands = graspCandidates(s.grasp_point, Eigen::Vector3d::Zero(), s, opt);
  checkCandidate(cands[0], s, g, 0.1, opt);
  EXPECT_EQ(cands[0].status, "ok") << cands[0].detail;
  // And the planner reports the low one as colliding, with the table named.
  const json plan = planFirst(build({boxPoints(0.5, 0.0, Eigen::Vector3d(0.05, 0.05, 0.025), kEye)}));
  EXPECT_EQ(plan["objects"][0]["status"], "collides");
  EXPECT_NE(plan["objects"][0]["reason"].get<std::string>().find("with the table"), std::string::npos);
}

TEST(GraspSearch, PlansAreDeterministicAndTakeATallCylinderFromTheSide) {
  const auto target = cylinderPoints(0.5, 0.05, 0.033, 0.2, kEye);
  const auto other = boxPoints(0.5, -0.1, Eigen::Vector3d(0.08, 0.08, 0.1), kEye);
  const Built b = build({target, other});
  const json p1 = planFirst(b, 2), p2 = planFirst(b, 2);
  EXPECT_EQ(p1.dump(), p2.dump());
  EXPECT_EQ(p1["summary"]["planned"], 2) << p1["objects"].dump();
  // The bottle-like cylinder is too tall for the fingers from above: taken from the side.
  EXPECT_EQ(p1["objects"][0]["grasp"]["approach"], "side");
  const auto pb = p1["objects"][0]["grasp"]["point_base"].get<std::vector<double>>();
  EXPECT_LT((Eigen::Vector3d(pb[0], pb[1], pb[2]) - Eigen::Vector3d(0.5, 0.05, 0.1)).norm(), 0.005);
}

}  // namespace
}  // namespace ccvfh::grasp
