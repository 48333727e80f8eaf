// The points the candidate checks need: the scene cloud segments.json was made from, and which
// of its points belong to which object (the object clouds are copies of scene points).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <future>
#include <unordered_map>

#include "grasp/planner.hpp"
#include "io/camera_intrinsics.hpp"
#include "io/cloud_io.hpp"
#include "io/input_error.hpp"
#include "io/parallel_for.hpp"
#include "io/rgbd_pair.hpp"

namespace ccvfh::grasp {
namespace {

namespace fs = std::filesystem;

struct PointKey {
  std::uint32_t x, y, z;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^ (static_cast<std::size_t>(k.y) * 19349663u) ^
           (static_cast<std::size_t>(k.z) * 83492791u);
  }
};
PointKey keyOf(float x, float y, float z) {
  PointKey k{};
  std::memcpy(&k.x, &x, 4), std::memcpy(&k.y, &y, 4), std::memcpy(&k.z, &z, 4);
  return k;
}

fs::path sceneCloudPath(const SegmentedScene& scene, const std::string& cloud) {
  if (!cloud.empty()) return cloud;
  const fs::path given = scene.input_path;
  if (fs::exists(given)) return given;
  const fs::path beside = scene.segments_file.parent_path() / given;
  if (given.is_relative() && fs::exists(beside)) return beside;
  throw io::InputError(scene.segments_file,
                       "its scene cloud \"" + scene.input_path + "\" (input.path) is not found",
                       "pass --cloud FILE for each --segments, or --approach paper (no collision check)");
}

// The scene cloud's finite points; a depth image (an RGB-D pair's, as ccvfh-segment records it)
// is turned into them directly, without the organised cloud a loader builds.
io::PixelPoints scenePixelPoints(const fs::path& path, const io::LoadOptions& lo) {
  if (!lo.depth.empty() && io::isColourImagePath(path)) return io::loadDepthPoints(path, lo.depth, lo.camera);
  const io::LoadedCloud lc = io::loadCloud(path, lo);
  io::PixelPoints out;
  out.width = lc.cloud->width;
  out.height = lc.cloud->height;
  const bool organised = out.height > 1 && std::size_t{out.width} * out.height == lc.cloud->points.size();
  if (organised) out.at_pixel.assign(lc.cloud->points.size(), -1);
  out.points.reserve(lc.cloud->points.size());
  for (std::size_t i = 0; i < lc.cloud->points.size(); ++i) {
    const auto& p = lc.cloud->points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (organised) out.at_pixel[i] = static_cast<std::int32_t>(out.points.size());
    out.points.emplace_back(p.x, p.y, p.z);
  }
  return out;
}

}  // namespace

void loadScenePoints(SegmentedScene& scene, const std::string& cloud) {
  const fs::path path = sceneCloudPath(scene, cloud);
  io::LoadOptions lo;
  lo.colour = false;
  if (cloud.empty() && !scene.depth_image.empty()) lo.depth = scene.depth_image;
  if (!scene.camera.is_null()) lo.camera = io::cameraFromJson(scene.camera, scene.segments_file);
  // The scene (a depth image to decode, most of the time) loads on a second thread while the
  // objects' clouds load here: neither needs the other until the points are matched below. Its
  // error, if any, is still the one reported first.
  std::future<io::PixelPoints> scene_cloud =
      std::async(std::launch::async, [&path, &lo] { return scenePixelPoints(path, lo); });
  std::vector<io::LoadedCloud> object_clouds;
  std::exception_ptr object_error;
  try {
    for (const SegmentedObject& o : scene.objects) {
      if (o.file.empty()) throw io::InputError(scene.segments_file, "object " + std::to_string(o.id) + " has no \"file\"",
                                               "planning needs each object's cloud (ccvfh-segment writes it)");
      object_clouds.push_back(io::loadCloud(scene.segments_file.parent_path() / o.file));
    }
  } catch (...) {
    object_error = std::current_exception();
  }
  io::PixelPoints sp = scene_cloud.get();
  if (object_error) std::rethrow_exception(object_error);
  scene.cloud = path.string();
  // An object cut from an organised scene is the crop of its pixel box (ccvfh-segment), so its
  // points are found at their pixels; any other object cloud through a hash of the coordinates,
  // built only when one needs it (hashing a frame's 300k points had been a third of planning).
  const std::size_t W = sp.width, H = sp.height;
  const bool organised = H > 1 && !sp.at_pixel.empty();
  const std::vector<std::int32_t>& at_pixel = sp.at_pixel;
  scene.scene_points = std::move(sp.points);
  std::unordered_map<PointKey, std::size_t, PointKeyHash> index;
  auto byCoordinates = [&](float x, float y, float z) -> long {
    if (index.empty())
      for (std::size_t i = 0; i < scene.scene_points.size(); ++i) {
        const Eigen::Vector3f& q = scene.scene_points[i];
        index.emplace(keyOf(q.x(), q.y(), q.z()), i);
      }
    const auto it = index.find(keyOf(x, y, z));
    return it == index.end() ? -1 : static_cast<long>(it->second);
  };
  scene.owner.assign(scene.scene_points.size(), 0);
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    SegmentedObject& o = scene.objects[k];
    const fs::path file = scene.segments_file.parent_path() / o.file;
    const io::LoadedCloud& oc = object_clouds[k];
    const auto& [bx, by, bw, bh] = o.pixel_box;
    const bool crop = organised && bw > 0 && oc.cloud->width == static_cast<std::uint32_t>(bw) &&
                      oc.cloud->height == static_cast<std::uint32_t>(bh) &&
                      static_cast<std::size_t>(bx) + static_cast<std::size_t>(bw) <= W &&
                      static_cast<std::size_t>(by) + static_cast<std::size_t>(bh) <= H;
    o.cloud_points.clear();
    o.cloud_points.reserve(std::min(o.points, oc.cloud->points.size()));
    std::size_t matched = 0;
    for (std::size_t i = 0; i < oc.cloud->points.size(); ++i) {
      const auto& p = oc.cloud->points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      o.cloud_points.emplace_back(p.x, p.y, p.z);
      long at = -1;
      if (crop) {
        const std::size_t w = static_cast<std::size_t>(bw);
        const std::size_t u = static_cast<std::size_t>(bx) + i % w, v = static_cast<std::size_t>(by) + i / w;
        at = at_pixel[v * W + u];
        if (at >= 0 && scene.scene_points[at].cast<double>() != o.cloud_points.back()) at = -1;
      }
      if (at < 0) at = byCoordinates(p.x, p.y, p.z);
      if (at >= 0 && scene.owner[at] == 0) scene.owner[at] = o.id, ++matched;
    }
    if (o.cloud_points.empty() || matched < o.cloud_points.size() * 9 / 10)
      throw io::InputError(file, "its points are not points of the scene cloud " + path.string(),
                           "pass the cloud segments.json was made from (--cloud)");
  }
  scene.has_points = true;
}

namespace {
Eigen::Vector4d basePlane(const SegmentedScene& scene, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d n_c = scene.plane.head<3>() / scene.plane.head<3>().norm();
  const double d_c = scene.plane[3] / scene.plane.head<3>().norm();
  const Eigen::Vector3d n_b = T.linear() * n_c;
  return {n_b.x(), n_b.y(), n_b.z(), d_c - n_b.dot(T.translation())};
}
}  // namespace

SceneGeometry sceneGeometry(const SegmentedScene& scene, const RobotModel& robot, int jobs) {
  const Eigen::Isometry3d& T = robot.camera_to_base;
  const Eigen::Vector4d plane_b = basePlane(scene, T);
  SceneGeometry g;
  g.extents.resize(scene.objects.size());
  g.solid_samples.resize(scene.objects.size());
  io::parallelFor(
      scene.objects.size(), jobs,
      [&](std::size_t k) {
        std::vector<Eigen::Vector3d> pts;
        pts.reserve(scene.objects[k].cloud_points.size());
        for (const auto& p : scene.objects[k].cloud_points) pts.push_back(T * p);
        g.extents[k] = estimateObjectExtent(pts, plane_b);
        g.solid_samples[k] = g.extents[k].surfaceSamples(0.005);
      },
      nullptr);
  const double norm = plane_b.head<3>().norm();
  g.up = plane_b.head<3>() / norm;
  g.offset = plane_b[3] / norm;
  return g;
}

GraspScene graspTarget(const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                       const RobotModel& robot, const PlanOptions& options) {
  const SegmentedObject& object = scene.objects[k];
  GraspScene g;
  const Eigen::Isometry3d& T = robot.camera_to_base;
  g.target.reserve(object.cloud_points.size());
  for (const auto& p : object.cloud_points) g.target.push_back(T * p);
  g.extent = geometry.extents[k];
  g.up = g.extent.up;
  g.plane_offset = g.extent.plane_offset;
  g.grasp_point = options.grasp_point == "visible-centroid" ? T * object.centroid : g.extent.centre;
  return g;
}

void addObstacles(GraspScene& g, const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                  const RobotModel& robot, const PlanOptions& options) {
  const SegmentedObject& object = scene.objects[k];
  const std::vector<ObjectExtent>& extents = geometry.extents;
  const Gripper& gr = robot.gripper;
  const double reach = robot.approach_offset + gr.finger_length + gr.palm.z() + gr.palm.norm() + gr.max_opening +
                       options.candidates.collision_margin;
  std::vector<const std::vector<Eigen::Vector3d>*> solids;
  for (std::size_t j = 0; j < scene.objects.size(); ++j)
    if (j != k && (extents[j].centre - g.grasp_point).norm() < reach + 0.3) solids.push_back(&geometry.solid_samples[j]);
  // Room for every candidate at once: grown by push_back, the copies of a frame's 100k points
  // and their fresh pages had been a fifth of planning (perf samples on a table_1 frame); the
  // pages of the unused tail are never touched.
  std::size_t most = scene.scene_points.size();
  for (const auto* s : solids) most += s->size();
  g.obstacles.clear();
  g.obstacles.reserve(most);
  auto add = [&](const Eigen::Vector3d& p) {
    if ((p - g.grasp_point).norm() > reach) return;
    if (g.up.dot(p) + g.plane_offset <= options.candidates.table_band) return;
    g.obstacles.push_back(p);
  };
  // The extent's up is the plane's, or its opposite for an object fitted below it; the scene's
  // heights then serve with their sign (negation is exact), else each point is measured.
  const double sign = g.up == geometry.up ? 1 : g.up == -geometry.up ? -1 : 0;
  const double band = options.candidates.table_band;
  const Eigen::Isometry3d& T = robot.camera_to_base;
  // A point out of reach is refused by add(); measured in the camera frame (camera_to_base is a
  // rotation to rounding, robot_model.cpp), most of a frame's points are refused before their
  // transform, which had been most of the gathering's time. The 1 um is many orders beyond the
  // rounding of either frame, so every point add() keeps is still measured there.
  const Eigen::Vector3d grasp_camera = T.inverse() * g.grasp_point;
  const double out_of_reach = (reach + 1e-6) * (reach + 1e-6);
  for (std::size_t i = 0; i < scene.scene_points.size(); ++i) {
    if (scene.owner[i] == object.id) continue;
    const Eigen::Vector3d p = scene.scene_points[i].cast<double>();
    if ((p - grasp_camera).squaredNorm() > out_of_reach) continue;
    const Eigen::Vector3d q = T * p;
    if (sign != 0 && sign * (geometry.up.dot(q) + geometry.offset) <= band) continue;
    add(q);
  }
  // The other objects' hidden backs: their fitted solids, sampled. The camera sees a neighbour's
  // front only; the fingers may pass behind it.
  for (const auto* s : solids)
    for (const auto& p : *s) add(p);
}

GraspScene graspScene(const SegmentedScene& scene, std::size_t k, const SceneGeometry& geometry,
                      const RobotModel& robot, const PlanOptions& options) {
  GraspScene g = graspTarget(scene, k, geometry, robot, options);
  addObstacles(g, scene, k, geometry, robot, options);
  return g;
}

}  // namespace ccvfh::grasp
