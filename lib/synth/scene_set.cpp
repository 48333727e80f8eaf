#include "synth/scene_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>

#include "io/atomic_file.hpp"
#include "io/cloud_io.hpp"
#include "io/json_file.hpp"
#include "synth/catalogue.hpp"
#include "synth/clutter_layout.hpp"
#include "synth/kinect_model.hpp"
#include "synth/object_set.hpp"
#include "synth/scene_layout.hpp"
#include "io/parallel_for.hpp"
#include "io/math_constants.hpp"

namespace ccvfh::synth {
namespace {

constexpr int kMinVisiblePoints = 300;
constexpr const char* kBackgroundConvention =
    "mOSD: 0 no return, 1 table, 2-9 what stands behind or below the table (2 wall, 3 sill, 4 shelves, 5 blinds, "
    "6 the table's edge, 7 the floor; not objects), 10 k for object k (k >= 2)";  // "every object visible": enough points to segment and describe

std::string sceneName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "scene_%03d", index);
  return buf;
}

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json mat4(const Eigen::Matrix3d& r, const Vec3& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({r(i, 0), r(i, 1), r(i, 2), t[i]});
  rows.push_back({0.0, 0.0, 0.0, 1.0});
  return rows;
}

// Footprint radius on the table: half the larger horizontal extent.
double footprint(const ObjectModel& m) {
  const Vec3 d = m.shape->dimensions();
  return 0.5 * std::hypot(d.x(), d.y()) * (m.instance == "cup" ? 1.0 : 0.8) + 0.005;
}

using Layout = SceneLayout;

// models[0, class_models) are the classes' objects, the rest distractors.
Layout drawLayout(const SceneSetOptions& o, const std::vector<ObjectModel>& models, std::size_t class_models, Rng& rng) {
  Layout L;
  // Table top at world z = 0, 1.6 x 1.0 m; beyond it the sensor gets no return (open room).
  L.table.x0 = -0.8; L.table.x1 = 0.8; L.table.y0 = -0.5; L.table.y1 = 0.5;
  const int look = uniformInt(rng, 0, 2);
  if (look == 0) { L.table.hsv_a = {28, 0.45, 0.55}; L.table.hsv_b = {22, 0.55, 0.38}; L.table.grain = 70; }
  else if (look == 1) { L.table.hsv_a = {40, 0.05, 0.82}; L.table.hsv_b = {40, 0.07, 0.74}; }
  else { L.table.hsv_a = {210, 0.06, 0.45}; L.table.hsv_b = {210, 0.08, 0.38}; }
  L.table.seed = rng();
  const Vec3 target(uniform(rng, -0.08, 0.08), uniform(rng, -0.05, 0.1), 0.04);
  const double dist = uniform(rng, 0.75, 1.25), elev = uniform(rng, 30, 65) * kPi / 180;
  const double az = uniform(rng, -55, 55) * kPi / 180;
  const Vec3 eye = target + dist * Vec3(std::sin(az) * std::cos(elev), -std::cos(az) * std::cos(elev), std::sin(elev));
  L.camera = CameraPose::lookAt(eye, target, gaussian(rng, 0.03));
  L.light.to_light = Vec3(uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.4), uniform(rng, 0.7, 1.0)).normalized();
  drawCaptureConditions(rng, L.light, L.sensor);

  const int n = uniformInt(rng, o.min_objects, o.max_objects);
  std::vector<std::size_t> order(class_models);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<Vec3> positions;
  // Places models[i] near the target, clear of the objects already placed; false when the table
  // is too crowded for it (the scene then has fewer objects).
  auto place = [&](std::size_t i) {
    const ObjectModel& m = models[i];
    const double r = footprint(m);
    Vec3 pos;
    bool ok = false;
    for (int attempt = 0; attempt < 200 && !ok; ++attempt) {
      // Objects gather around the point the camera looks at, close enough to occlude each other.
      const double rad = 0.24 * std::sqrt(uniform(rng, 0, 1)), ang = uniform(rng, 0, 2 * kPi);
      pos = Vec3(target.x() + rad * std::cos(ang), target.y() + rad * std::sin(ang), 0);
      ok = true;
      for (std::size_t q = 0; q < positions.size(); ++q) {
        const double rq = footprint(*L.models[q]);
        if ((pos - positions[q]).head<2>().norm() < r + rq + 0.01) { ok = false; break; }
      }
    }
    if (!ok) return false;
    const double yaw = uniform(rng, -kPi, kPi);
    PlacedShape p;
    p.shape = m.shape.get();
    p.rotation = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix() * m.rest_rotation;
    p.translation = pos + Vec3(0, 0, m.rest_height);
    p.id = static_cast<int>(L.placed.size()) + 2;  // mOSD: objects are k >= 2
    L.models.push_back(&m);
    L.placed.push_back(p);
    L.yaw.push_back(yaw);
    positions.push_back(pos);
    return true;
  };
  for (int j = 0; j < n; ++j) place(order[static_cast<std::size_t>(j)]);
  L.class_objects = static_cast<int>(L.placed.size());
  // Distractors after the class objects, so that a set without them draws exactly as before.
  const int distractor_models = static_cast<int>(models.size() - class_models);
  for (int j = 0; j < o.distractors && distractor_models > 0; ++j)
    place(class_models + static_cast<std::size_t>(uniformInt(rng, 0, distractor_models - 1)));
  return L;
}

// The Table II objects, then the distractors.
const std::vector<ObjectModel>& sceneModels() {
  static const std::vector<ObjectModel> models = [] {
    std::vector<ObjectModel> m = table2Models();
    for (auto& d : distractorModels()) m.push_back(std::move(d));
    return m;
  }();
  return models;
}
std::size_t classModels() {
  static const std::size_t n = table2Models().size();
  return n;
}

// The layout of scene `index` and its frame: drawn again until every object shows enough points.
struct DrawnScene {
  Layout layout;
  RenderedFrame frame;
  std::vector<int> visible;  // points per object id
};

// Pixels of each object id, for ids up to `max_id` (objects are 2, 3, ...).
std::vector<int> visiblePoints(const RenderedFrame& fr, int max_id) {
  std::vector<int> visible(static_cast<std::size_t>(max_id) + 1, 0);
  for (int id : fr.id)
    if (id >= 2 && id <= max_id) ++visible[static_cast<std::size_t>(id)];
  return visible;
}

DrawnScene drawScene(const SceneSetOptions& o, int index) {
  const bool clutter = !o.clutter.empty();
  Rng rng(clutter ? deriveSeed(o.seed, "clutter-" + o.clutter, {static_cast<std::uint64_t>(index)})
                  : deriveSeed(o.seed, "scene", {static_cast<std::uint64_t>(index)}));
  const Intrinsics k;
  DrawnScene d;
  for (int attempt = 0;; ++attempt) {
    d.layout = clutter ? drawClutterLayout(o.clutter, rng) : drawLayout(o, sceneModels(), classModels(), rng);
    const Layout& L = d.layout;
    const bool enough = clutter || L.class_objects >= o.min_objects;
    if (enough) {
      const RenderWindow frame{0, 0, k.width, k.height};
      if (L.background.empty()) {
        d.frame = renderFrame(L.placed, L.table, L.camera, k, L.light, L.sensor, frame, rng());
      } else {
        std::vector<PlacedShape> all = L.placed;
        all.insert(all.end(), L.background.begin(), L.background.end());
        d.frame = renderFrame(all, L.table, L.camera, k, L.light, L.sensor, frame, rng());
      }
      d.visible = visiblePoints(d.frame, static_cast<int>(L.placed.size()) + 1);
      bool all = true;
      for (std::size_t j = 0; j < L.placed.size(); ++j) all = all && d.visible[j + 2] >= kMinVisiblePoints;
      if (all && (!clutter || clutterFrameAccepted(o.clutter, d.frame))) break;
    }
    if (attempt > 500) throw std::logic_error("renderScene: no layout with every object visible");
  }
  return d;
}

// The cloud, labels and scene_NNN.json of a rendered frame.
SceneResult sceneResult(const Layout& L, const RenderedFrame& fr, const std::vector<int>& visible, const std::string& name) {
  static const std::vector<Vec3> centroids = [] {
    std::vector<Vec3> c;
    for (const auto& m : sceneModels()) c.push_back(m.shape->volumeCentroid());
    return c;
  }();
  // The fixed models' centroids are integrated once; a clutter scene's own models each time.
  auto centroidOf = [](const ObjectModel* m) {
    const std::vector<ObjectModel>& fixed = sceneModels();
    if (m >= fixed.data() && m < fixed.data() + fixed.size()) return centroids[static_cast<std::size_t>(m - fixed.data())];
    return m->shape->volumeCentroid();
  };
  const Intrinsics k;
  SceneResult res;
  res.cloud.width = static_cast<std::uint32_t>(k.width);
  res.cloud.height = static_cast<std::uint32_t>(k.height);
  res.cloud.resize(static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height));
  res.cloud.width = static_cast<std::uint32_t>(k.width);
  res.cloud.height = static_cast<std::uint32_t>(k.height);
  res.cloud.is_dense = false;
  res.labels.resize(res.cloud.size());
  res.labels.width = res.cloud.width;
  res.labels.height = res.cloud.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Vec3> vis_sum(visible.size(), Vec3::Zero());  // by object id
  const RenderWindow& w = fr.window;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      // Outside a render window: no return, as beyond the table's edge.
      const bool inside = u >= w.u0 && u < w.u1 && v >= w.v0 && v < w.v1;
      const std::size_t i = inside ? fr.index(u, v) : 0;
      pcl::PointXYZRGB& p = res.cloud[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u)];
      const std::uint32_t rgb = inside ? fr.rgb[i] : 0u;
      p.r = static_cast<std::uint8_t>((rgb >> 16) & 0xff);
      p.g = static_cast<std::uint8_t>((rgb >> 8) & 0xff);
      p.b = static_cast<std::uint8_t>(rgb & 0xff);
      const float z = inside ? fr.depth[i] : nan;
      std::uint32_t label = 0;
      if (std::isnan(z)) {
        p.x = p.y = p.z = nan;
      } else {
        p.z = z;
        p.x = static_cast<float>((u - k.cx) * z / k.f);
        p.y = static_cast<float>((v - k.cy) * z / k.f);
        const int id = fr.id[i];
        label = id == 0 ? 1u : id >= kBackgroundId ? static_cast<std::uint32_t>(2 + id - kBackgroundId)
                                                   : static_cast<std::uint32_t>(10 * id);
        if (id >= 2 && id < kBackgroundId) vis_sum[static_cast<std::size_t>(id)] += Vec3(p.x, p.y, p.z);
      }
      res.labels[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u)].label = label;
    }

  // Camera frame = R^T (world - eye).
  const Eigen::Matrix3d Rcw = L.camera.axes.transpose();
  const Vec3 tcw = -Rcw * L.camera.position;
  const Vec3 n_cam = Rcw * Vec3(0, 0, 1);
  const double d_cam = -n_cam.dot(Rcw * Vec3(0, 0, L.table.z) + tcw);
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t j = 0; j < L.placed.size(); ++j) {
    const ObjectModel& m = *L.models[j];
    const PlacedShape& p = L.placed[j];
    const int kid = p.id;
    const Vec3 centroid_world = p.rotation * centroidOf(L.models[j]) + p.translation;
    const Vec3 dim = m.shape->dimensions();
    const std::size_t nvis = static_cast<std::size_t>(visible[static_cast<std::size_t>(kid)]);
    objects.push_back({{"k", kid},
                       {"label", 10 * kid},
                       {"class", m.category},
                       {"instance", m.instance},
                       {"centroid", vec(Rcw * centroid_world + tcw)},
                       {"visible_centroid", vec(vis_sum[static_cast<std::size_t>(kid)] / static_cast<double>(nvis))},
                       {"visible_points", nvis},
                       {"pose", {{"position_world", vec(p.translation)},
                                 {"yaw_deg", L.yaw[j] * 180 / kPi},
                                 {"object_to_camera", mat4(Rcw * p.rotation, Rcw * p.translation + tcw)}}},
                       {"dimensions", vec(dim)}});
    if (j < L.relations.size() && !L.relations[j].is_null()) {
      objects.back()["model"] = m.description;
      objects.back().update(L.relations[j]);
    }
  }
  res.description = {
      {"scene", name},
      {"cloud", name + ".pcd"},
      {"labels", name + "_labels.pcd"},
      {"frame", "camera optical frame (x right, y down, z forward), metres"},
      {"intrinsics", {{"f", k.f}, {"cx", k.cx}, {"cy", k.cy}, {"width", k.width}, {"height", k.height}}},
      {"camera", {{"position_world", vec(L.camera.position)},
                  {"camera_to_world", mat4(L.camera.axes, L.camera.position)},
                  {"world_to_camera", mat4(Rcw, tcw)},
                  {"world", "x, y on the table top, z up, origin at the table centre"}}},
      {"table", {{"label", 1}, {"plane_camera", {n_cam.x(), n_cam.y(), n_cam.z(), d_cam}},
                 {"extent_world", {L.table.x0, L.table.x1, L.table.y0, L.table.y1}}}},
      {"labels_convention", "mOSD: 0 no return, 1 table, 10 k for object k (k >= 2)"},
      {"objects", objects}};
  if (!L.background_json.is_null()) {
    res.description["background"] = L.background_json;
    res.description["labels_convention"] = kBackgroundConvention;
  }
  return res;
}

}  // namespace

SceneResult renderScene(const SceneSetOptions& o, int index) {
  const DrawnScene d = drawScene(o, index);
  return sceneResult(d.layout, d.frame, d.visible, sceneName(index));
}

std::vector<SceneResult> renderIsolatedObjects(const SceneSetOptions& o, int index) {
  const DrawnScene d = drawScene(o, index);
  const Intrinsics k;
  std::vector<SceneResult> out;
  for (std::size_t j = 0; j < d.layout.placed.size(); ++j) {
    Layout alone = d.layout;
    alone.placed = {d.layout.placed[j]};
    alone.models = {d.layout.models[j]};
    alone.yaw = {d.layout.yaw[j]};
    const int kid = alone.placed[0].id;
    RenderWindow window{0, 0, k.width, k.height};
    if (o.isolate_margin > 0) {
      const PlacedShape& ps = alone.placed[0];
      const Vec3 centre = ps.rotation * ps.shape->boundingCentre() + ps.translation;
      window = projectSphere(alone.camera, k, centre, ps.shape->boundingRadius(), o.isolate_margin);
    }
    const RenderedFrame fr = renderFrame(alone.placed, alone.table, alone.camera, k, alone.light, alone.sensor, window,
                                         deriveSeed(o.seed, "isolated", {static_cast<std::uint64_t>(index),
                                                                         static_cast<std::uint64_t>(kid)}));
    const std::vector<int> visible = visiblePoints(fr, kid);
    out.push_back(sceneResult(alone, fr, visible, sceneName(index) + "_k" + std::to_string(kid)));
  }
  return out;
}

SceneSetSummary generateScenes(const SceneSetOptions& o, const io::ProgressCallback& progress) {
  o.check();
  io::ensureDirectory(o.output);
  // Per scene index, the scenes written for it: one, or with --isolate one per object.
  std::vector<std::vector<nlohmann::json>> written(static_cast<std::size_t>(o.count));
  io::parallelFor(static_cast<std::size_t>(o.count), o.jobs, [&](std::size_t i) {
    const int s = o.first_index + static_cast<int>(i);
    const std::vector<SceneResult> results =
        o.isolate ? renderIsolatedObjects(o, s) : std::vector<SceneResult>{renderScene(o, s)};
    for (const SceneResult& r : results) {
      const std::string name = r.description["scene"];
      io::saveCloud(o.output / (name + ".pcd"), r.cloud);
      io::saveLabels(o.output / (name + "_labels.pcd"), r.labels);
      io::writeJsonFile(o.output / (name + ".json"), r.description);
      nlohmann::json classes = nlohmann::json::array();
      for (const auto& ob : r.description["objects"]) classes.push_back(ob["instance"]);
      written[i].push_back({{"scene", name}, {"cloud", name + ".pcd"}, {"labels", name + "_labels.pcd"},
                            {"json", name + ".json"}, {"objects", classes}});
    }
  }, progress);
  SceneSetSummary sum;
  std::vector<nlohmann::json> index;
  for (auto& w : written)
    for (auto& e : w) {
      sum.objects += static_cast<int>(e["objects"].size());
      index.push_back(std::move(e));
    }
  sum.scenes = static_cast<int>(index.size());
  nlohmann::json models = nlohmann::json::array();
  // A clutter scene's models are its own, described in its scene_NNN.json.
  if (o.clutter.empty())
    for (const auto& m : table2Models()) models.push_back({{"class", m.category}, {"instance", m.instance}, {"model", m.description}});
  if (o.distractors > 0)
    for (const auto& m : distractorModels())
      models.push_back({{"class", m.category}, {"instance", m.instance}, {"model", m.description}});
  io::writeJsonFile(o.output / "scenes.json",
                    {{"generator", "ccvfh-synth scenes"}, {"options", o.toJson()},
                     {"sensor", sensorDescription(SensorModel{}, Intrinsics{})}, {"objects", models},
                     {"labels_convention", o.clutter == "background" ? kBackgroundConvention
                                                                      : "mOSD: 0 no return, 1 table, 10 k for object k (k >= 2)"},
                     {"scenes", index}});
  return sum;
}

}  // namespace ccvfh::synth
