#include "grasp/grasp_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/input_error.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::grasp {
namespace {

// Inside box b swept by `sweep` towards tool -z (back along the approach), grown by `margin`.
bool inSweptBox(const Eigen::Vector3d& p, const ToolBox& b, double sweep, double margin) {
  return p.x() >= b.min.x() - margin && p.x() <= b.max.x() + margin && p.y() >= b.min.y() - margin &&
         p.y() <= b.max.y() + margin && p.z() >= b.min.z() - sweep - margin && p.z() <= b.max.z() + margin;
}

std::string metres(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v << " m";
  return s.str();
}

// A horizontal basis of the support plane: h1 along base x as seen in the plane.
void planeBasis(const Eigen::Vector3d& up, Eigen::Vector3d& h1, Eigen::Vector3d& h2) {
  h1 = Eigen::Vector3d::UnitX() - up * up.x();
  if (h1.norm() < 1e-6) h1 = Eigen::Vector3d::UnitY() - up * up.y();
  h1.normalize();
  h2 = up.cross(h1);
}

}  // namespace

void CandidateOptions::check() const {
  if (top_down_yaws < 1 || top_down_yaws > 36) throw io::InputError("--top-down-yaws must be within 1..36");
  if (side_approaches < 0 || side_approaches > 12) throw io::InputError("--side-approaches must be within 0..12");
  if (!(collision_margin >= 0 && collision_margin <= 0.05)) throw io::InputError("--collision-margin must be within [0, 0.05] m");
  if (!(table_clearance >= 0 && table_clearance <= 0.05)) throw io::InputError("table clearance must be within [0, 0.05] m");
  if (!(table_band >= 0 && table_band <= 0.05)) throw io::InputError("--table-band must be within [0, 0.05] m");
}

Eigen::Isometry3d toolPose(const Eigen::Vector3d& position, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(2) = approach;
  t.linear().col(1) = closing;
  t.linear().col(0) = closing.cross(approach);
  t.translation() = position;
  return t;
}

std::vector<GraspCandidate> graspCandidates(const Eigen::Vector3d& grasp_point, const Eigen::Vector3d& base_origin,
                                            const GraspScene& scene, const CandidateOptions& options) {
  Eigen::Vector3d h1, h2;
  planeBasis(scene.up, h1, h2);
  const Eigen::Vector3d out = grasp_point - base_origin;
  const double azimuth = std::atan2(out.dot(h2), out.dot(h1));
  // First yaw: across a box's narrow side, or across the base-to-object line (as the paper's
  // round objects), so that the wrist turns little.
  double first = azimuth + kPi / 2;
  if (scene.extent.shape == "box") {
    const Eigen::Vector3d narrow = scene.extent.half_a < scene.extent.half_b ? scene.extent.axis_a : scene.extent.axis_b;
    first = std::atan2(narrow.dot(h2), narrow.dot(h1));
  }
  std::vector<GraspCandidate> out_c;
  for (int k = 0; k < options.top_down_yaws; ++k) {
    double yaw = wrapToPi(first + k * kPi / options.top_down_yaws);
    // A parallel gripper is the same at yaw + pi: take the one that turns the wrist least.
    if (std::cos(yaw - (azimuth + kPi / 2)) < 0) yaw = wrapToPi(yaw + kPi);
    GraspCandidate c;
    c.approach = "top_down";
    c.yaw = yaw;
    c.pose = toolPose(grasp_point, -scene.up, std::cos(yaw) * h1 + std::sin(yaw) * h2);
    out_c.push_back(c);
  }
  for (int k = 0; k < options.side_approaches; ++k) {
    const int step = (k + 1) / 2 * (k % 2 ? -1 : 1);  // 0, -1, +1, -2, +2, ...
    const double yaw = wrapToPi(azimuth + step * kPi / 6);
    const Eigen::Vector3d a = std::cos(yaw) * h1 + std::sin(yaw) * h2;
    GraspCandidate c;
    c.approach = "side";
    c.yaw = yaw;
    c.pose = toolPose(grasp_point, a, scene.up.cross(a).normalized());
    out_c.push_back(c);
  }
  return out_c;
}

void checkCandidate(GraspCandidate& c, const GraspScene& scene, const Gripper& g, double approach_offset,
                    const CandidateOptions& options) {
  const Eigen::Isometry3d inv = c.pose.inverse();
  const double tip = g.tip_beyond_tcp, root = tip - g.finger_length;
  // The object's extent across the closing direction within the finger pads: the largest of what
  // is seen there and of the fitted whole object (its hidden back).
  double visible = 0;
  for (const auto& p : scene.target) {
    const Eigen::Vector3d t = inv * p;
    if (std::abs(t.x()) <= g.finger_width / 2 && t.z() >= root && t.z() <= tip) visible = std::max(visible, std::abs(t.y()));
  }
  double h0 = 1e300, h1 = -1e300;
  for (double x : {-g.finger_width / 2, g.finger_width / 2})
    for (double z : {root, tip}) {
      const double h = scene.up.dot(c.pose * Eigen::Vector3d(x, 0, z)) + scene.plane_offset;
      h0 = std::min(h0, h), h1 = std::max(h1, h);
    }
  const double model = scene.extent.halfWidth(c.pose.linear().col(1), h0, h1);
  c.width = 2 * std::max(visible, model);
  c.opening = std::min(g.max_opening, c.width + 2 * g.approach_clearance);
  c.colliding_points = 0;
  if (c.width > g.max_opening) {
    c.status = "too_wide";
    c.detail = "the object is " + metres(c.width) + " wide across the fingers; the gripper opens " + metres(g.max_opening);
    return;
  }
  const auto boxes = gripperBoxes(g, c.opening);
  double lowest = 1e300;
  for (const ToolBox& b : boxes)
    for (int corner = 0; corner < 8; ++corner)
      for (double sweep : {0.0, approach_offset}) {
        const Eigen::Vector3d p((corner & 1) ? b.max.x() : b.min.x(), (corner & 2) ? b.max.y() : b.min.y(),
                                ((corner & 4) ? b.max.z() : b.min.z()) - sweep);
        lowest = std::min(lowest, scene.up.dot(c.pose * p) + scene.plane_offset);
      }
  if (lowest < options.table_clearance) {
    c.status = "below_table";
    c.detail = "the gripper would reach " + metres(lowest) + " above the support plane";
    return;
  }
  // The object itself must stay in front of the palm. How far it reaches back from the tool
  // centre point (along -approach): its fitted top from above, half its fitted extent from the
  // side, or what is seen within the palm's footprint (99th percentile: not a stray pixel).
  // Within the fingers it is narrower than the opening (the width above), so only the palm can
  // land on it.
  const Eigen::Vector3d a = c.pose.linear().col(2);
  const Eigen::Vector3d tcp = c.pose.translation();
  double back = 0;
  if (scene.extent.shape != "visible") {
    if (a.dot(scene.up) < -0.9) {
      back = scene.extent.height - (scene.up.dot(tcp) + scene.plane_offset);
    } else {
      double p0 = 1e300, p1 = -1e300;
      for (double x : {boxes[2].min.x(), boxes[2].max.x()}) {
        const double h = scene.up.dot(c.pose * Eigen::Vector3d(x, 0, boxes[2].max.z())) + scene.plane_offset;
        p0 = std::min(p0, h), p1 = std::max(p1, h);
      }
      back = scene.extent.halfWidth(a, p0, p1) + (scene.extent.centre - tcp).dot(-a);
    }
  }
  std::vector<double> seen;
  for (const auto& p : scene.target) {
    const Eigen::Vector3d t = inv * p;
    if (std::abs(t.x()) <= boxes[2].max.x() && std::abs(t.y()) <= boxes[2].max.y()) seen.push_back(-t.z());
  }
  if (!seen.empty()) {
    const std::size_t i = std::min(seen.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(seen.size())));
    std::nth_element(seen.begin(), seen.begin() + static_cast<long>(i), seen.end());
    back = std::max(back, seen[i]);
  }
  const double palm_face = -boxes[2].max.z();  // = finger length - tip beyond the TCP
  if (back > palm_face) {
    c.status = "palm_hits_object";
    c.detail = "the object reaches " + metres(back) + " back from the grasp point; the palm is " + metres(palm_face) +
               " behind it";
    return;
  }
  // A point farther from the middle of the swept boxes' hull than its half diagonal is in none of
  // them: most obstacles (within the search's reach of the object) are, and the test in the base
  // frame spares them the transform, which had been most of the checks' time (perf annotate on a
  // table_1 frame). The bound's 1 um is many orders beyond the rounding of either frame, so no
  // point inside a box is skipped and the count is the same.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const ToolBox& b : boxes) {
    lo = lo.cwiseMin(b.min - Eigen::Vector3d(0, 0, approach_offset));
    hi = hi.cwiseMax(b.max);
  }
  lo.array() -= options.collision_margin;
  hi.array() += options.collision_margin;
  const Eigen::Vector3d middle = c.pose * ((lo + hi) / 2);
  const double bound = (hi - lo).norm() / 2 + 1e-6;
  for (const auto& p : scene.obstacles) {
    if ((p - middle).squaredNorm() > bound * bound) continue;
    const Eigen::Vector3d t = inv * p;
    for (const ToolBox& b : boxes)
      if (inSweptBox(t, b, approach_offset, options.collision_margin)) {
        ++c.colliding_points;
        break;
      }
  }
  if (c.colliding_points > 0) {
    c.status = "collides";
    c.detail = std::to_string(c.colliding_points) + " scene points of other objects in the gripper's path";
    return;
  }
  c.status = "ok";
  c.detail = "";
}

}  // namespace ccvfh::grasp
