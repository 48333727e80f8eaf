// The clutter groups hold what docs/synth.md says they hold: checked on the rendered truth and on
// the scene_NNN.json geometry of a few seeded scenes per group.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "io/cloud_io.hpp"
#include "io/input_error.hpp"
#include "synth/clutter_layout.hpp"
#include "synth/scene_set.hpp"
#include "support/test_support.hpp"

namespace ccvfh::synth {
namespace {
namespace fs = std::filesystem;

SceneResult clutterScene(const std::string& group, int index, std::uint64_t seed = 5) {
  SceneSetOptions o;
  o.output = "unused";
  o.count = 1;
  o.seed = seed;
  o.clutter = group;
  return renderScene(o, index);
}

// A scene's objects by their k (scene_NNN.json).
std::map<int, nlohmann::json> objectsByK(const SceneResult& r) {
  std::map<int, nlohmann::json> by_k;
  for (const auto& ob : r.description["objects"]) by_k[ob["k"].get<int>()] = ob;
  return by_k;
}

std::map<std::uint32_t, std::size_t> labelCounts(const SceneResult& r) {
  std::map<std::uint32_t, std::size_t> n;
  for (const auto& l : r.labels) ++n[l.label];
  return n;
}

// An object's footprint on the table from its scene_NNN.json entry: centre, half extents, yaw;
// round objects (cylinders, balls) as discs.
struct Foot {
  Eigen::Vector2d c, half;
  double yaw;
  bool round;
  double base, top;
};
Foot footOf(const nlohmann::json& ob) {
  Foot f;
  const auto& p = ob["pose"]["position_world"];
  f.c = {p[0].get<double>(), p[1].get<double>()};
  f.half = {0.5 * ob["dimensions"][0].get<double>(), 0.5 * ob["dimensions"][1].get<double>()};
  f.yaw = ob["pose"]["yaw_deg"].get<double>() * M_PI / 180;
  const std::string kind = ob["instance"];
  f.round = kind == "cylinder" || kind == "ball" || kind == "bowl" || kind == "mug" || kind == "plate";
  f.base = p[2].get<double>();
  f.top = f.base + ob["dimensions"][2].get<double>();
  return f;
}
// Signed distance from a table point to a footprint (negative inside).
double distanceTo(const Foot& f, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - f.c;
  if (f.round) return d.norm() - f.half.x();
  const Eigen::Vector2d l(std::cos(f.yaw) * d.x() + std::sin(f.yaw) * d.y(), -std::sin(f.yaw) * d.x() + std::cos(f.yaw) * d.y());
  const Eigen::Vector2d out = (l.cwiseAbs() - f.half).cwiseMax(0.0);
  const double in = std::min(0.0, std::max(std::abs(l.x()) - f.half.x(), std::abs(l.y()) - f.half.y()));
  return out.norm() + in;
}
// The smallest and the largest distance from a's outline (sampled every 0.5 mm or finer) to b's footprint.
std::pair<double, double> outlineDistances(const Foot& a, const Foot& b) {
  double best = 1e9, worst = -1e9;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    Eigen::Vector2d q;
    if (a.round) {
      q = a.c + a.half.x() * Eigen::Vector2d(std::cos(t), std::sin(t));
    } else {  // walk the rectangle's perimeter
      const double per = 4 * (a.half.x() + a.half.y()), s = per * i / n;
      Eigen::Vector2d l;
      const double w = 2 * a.half.x(), h = 2 * a.half.y();
      if (s < w) l = {-a.half.x() + s, -a.half.y()};
      else if (s < w + h) l = {a.half.x(), -a.half.y() + s - w};
      else if (s < 2 * w + h) l = {a.half.x() - (s - w - h), a.half.y()};
      else l = {-a.half.x(), a.half.y() - (s - 2 * w - h)};
      q = a.c + Eigen::Vector2d(std::cos(a.yaw) * l.x() - std::sin(a.yaw) * l.y(), std::sin(a.yaw) * l.x() + std::cos(a.yaw) * l.y());
    }
    best = std::min(best, distanceTo(b, q));
    worst = std::max(worst, distanceTo(b, q));
  }
  return {best, worst};
}
double gapBetween(const Foot& a, const Foot& b) { return outlineDistances(a, b).first; }

TEST(ClutterScenes, EveryGroupLabelsItsObjectsInTheMosdConvention) {
  for (const std::string& g : clutterGroups()) {
    const SceneResult r = clutterScene(g, 0);
    ASSERT_EQ(r.cloud.width, 640u);
    ASSERT_EQ(r.labels.size(), r.cloud.size());
    auto n = labelCounts(r);
    std::set<std::uint32_t> expected{0, 1};
    for (const auto& ob : r.description["objects"]) {
      const std::uint32_t label = ob["label"];
      EXPECT_GE(label, 20u) << g;
      EXPECT_EQ(label % 10, 0u) << g;
      EXPECT_EQ(n[label], ob["visible_points"].get<std::size_t>()) << g;
      EXPECT_GE(n[label], 300u) << g << ": object " << label << " is not visible enough";
      expected.insert(label);
    }
    if (r.description.contains("background"))
      for (const auto& part : r.description["background"]) expected.insert(part["label"].get<std::uint32_t>());
    for (const auto& [label, count] : n) EXPECT_TRUE(expected.count(label)) << g << ": label " << label;
    for (std::size_t i = 0; i < r.cloud.size(); ++i) ASSERT_EQ(r.labels[i].label == 0, std::isnan(r.cloud[i].z)) << g;
    EXPECT_GE(r.description["objects"].size(), 2u) << g;
  }
}

TEST(ClutterScenes, StackedObjectsRestOnAnotherObject) {
  for (int index = 0; index < 3; ++index) {
    const SceneResult r = clutterScene("stacked", index);
    const std::map<int, nlohmann::json> by_k = objectsByK(r);
    int stacked = 0;
    for (const auto& [k, ob] : by_k) {
      const int on = ob["rests_on"];
      const Foot f = footOf(ob);
      if (on == 0) {
        EXPECT_NEAR(f.base, 0.0, 1e-12) << "scene " << index << " object " << k;
        continue;
      }
      ASSERT_TRUE(by_k.count(on)) << on;
      const Foot carrier = footOf(by_k.at(on));
      EXPECT_NEAR(f.base, carrier.top, 1e-9) << "its bottom lies on its carrier's top";
      // Its whole footprint lies on the carrier's top.
      EXPECT_LE(distanceTo(carrier, f.c), -std::min(f.half.x(), f.half.y()) + 1e-9);
      EXPECT_LE(outlineDistances(f, carrier).second, 1e-6) << "every point of its outline lies over the carrier";
      ++stacked;
    }
    EXPECT_GE(stacked, 1) << "scene " << index << " has no stack";
  }
}

TEST(ClutterScenes, TouchingObjectsAreInContactAndNoObjectsOverlap) {
  int pairs = 0, same_colour = 0;
  for (int index = 0; index < 4; ++index) {
    const SceneResult r = clutterScene("touching", index);
    const auto& objects = r.description["objects"];
    for (std::size_t i = 0; i < objects.size(); ++i)
      for (std::size_t j = 0; j < objects.size(); ++j) {
        if (i == j) continue;
        const Foot a = footOf(objects[i]), b = footOf(objects[j]);
        const auto& touches = objects[i]["touches"];
        const bool touching = std::find(touches.begin(), touches.end(), objects[j]["k"]) != touches.end();
        const double gap = gapBetween(a, b);
        if (touching) {
          EXPECT_GT(gap, -1e-6) << "scene " << index << ": objects overlap";
          EXPECT_LT(gap, 0.0025) << "scene " << index << ": objects " << objects[i]["k"] << " and " << objects[j]["k"]
                                 << " are not in contact";
          pairs += i < j;
          same_colour += i < j && objects[i]["model"].value("palette_hsv", nlohmann::json()) ==
                                      objects[j]["model"].value("palette_hsv", nlohmann::json()) &&
                         objects[i]["model"].value("body_hsv", nlohmann::json()) ==
                             objects[j]["model"].value("body_hsv", nlohmann::json());
        } else {
          EXPECT_GT(gap, 0.009) << "scene " << index << ": objects not in contact are 1 cm apart";
        }
      }
  }
  EXPECT_GE(pairs, 4);
  EXPECT_GE(same_colour, 1) << "some touching pairs share a colour";
}

TEST(ClutterScenes, ThinObjectsLieFlat) {
  for (int index = 0; index < 3; ++index) {
    const SceneResult r = clutterScene("thin", index);
    int flat = 0;
    std::set<std::string> kinds;
    for (const auto& ob : r.description["objects"]) {
      const std::string kind = ob["instance"];
      if (kind == "book" || kind == "dvd_case" || kind == "catalogue") {
        EXPECT_LE(ob["dimensions"][2].get<double>(), 0.045);
        EXPECT_LT(ob["dimensions"][2].get<double>(), 0.5 * ob["dimensions"][1].get<double>());
        ++flat;
        kinds.insert(kind);
      }
    }
    EXPECT_GE(flat, 2) << "scene " << index;
    EXPECT_GE(r.description["objects"].size(), static_cast<std::size_t>(flat));
    EXPECT_LE(r.description["objects"].size(), static_cast<std::size_t>(flat) + 1);
  }
}

TEST(ClutterScenes, HeapsArePackedAndPiled) {
  for (int index = 0; index < 3; ++index) {
    const SceneResult r = clutterScene("heaps", index);
    const auto& objects = r.description["objects"];
    EXPECT_GE(objects.size(), 4u) << "scene " << index;
    int piled = 0, close = 0;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      piled += objects[i]["rests_on"].get<int>() != 0;
      for (std::size_t j = i + 1; j < objects.size(); ++j) {
        const Foot a = footOf(objects[i]), b = footOf(objects[j]);
        close += a.base == b.base && gapBetween(a, b) < 0.005;
      }
    }
    EXPECT_GE(piled, 1) << "scene " << index;
    EXPECT_GE(close, 1) << "scene " << index << ": no two objects within 5 mm";
  }
}

TEST(ClutterScenes, BackgroundStructuresAreInViewAndNeverObjects) {
  std::set<std::string> kinds;
  for (int index = 0; index < 8; ++index) {
    const SceneResult r = clutterScene("background", index);
    ASSERT_TRUE(r.description.contains("background"));
    auto n = labelCounts(r);
    std::size_t behind = 0;
    for (const auto& part : r.description["background"]) {
      const std::uint32_t label = part["label"];
      EXPECT_GE(label, 2u);
      EXPECT_LE(label, 9u) << "a background structure is not an object (labels 1..9)";
      behind += n[label];
      kinds.insert(part["kind"]);
    }
    EXPECT_GE(behind, 640u * 480u / 20u) << "scene " << index;
    // Every object stands on the table, in front of its back edge.
    const double back = r.description["table"]["extent_world"][3];
    for (const auto& ob : r.description["objects"]) EXPECT_LT(footOf(ob).c.y(), back);
  }
  EXPECT_GE(kinds.size(), 3u) << "the scenes show several kinds of background";
}

TEST(ClutterScenes, CroppedScenesCutObjectsAtTheImageBorderAndShowTheTablesEdgeAndTheFloor) {
  std::size_t edge_seen = 0, floor_seen = 0;
  for (int index = 0; index < 3; ++index) {
    const SceneResult r = clutterScene("cropped", index);
    std::set<std::uint32_t> cut;
    std::size_t beyond = 0, edge = 0, floor = 0;
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const std::uint32_t l = r.labels[static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u)].label;
        if ((u == 0 || v == 0 || u == 639 || v == 479) && l >= 20) cut.insert(l);
        beyond += l == 0 || l == 6 || l == 7;
        edge += l == 6;
        floor += l == 7;
      }
    EXPECT_GE(cut.size(), 1u) << "scene " << index << ": no object touches the image border";
    EXPECT_GE(beyond, 640u * 480u * 3 / 100) << "scene " << index << ": the table's edge is not in view";
    // The edge face lies under the table's top and the floor 75 cm below it, both labelled as no object.
    const double thick = r.description["background"][0]["thickness_m"];
    EXPECT_GE(thick, 0.018) << "scene " << index;
    EXPECT_EQ(r.description["background"][1]["kind"], "floor") << "scene " << index;
    edge_seen += edge > 0;
    floor_seen += floor >= 640u * 480u / 100u;
  }
  EXPECT_GE(edge_seen, 2u) << "the table's edge face is seen";
  EXPECT_GE(floor_seen, 2u) << "the floor is seen beyond the table";
}

TEST(ClutterScenes, HollowThingsAreOpenAndStandOnAPlatesFloor) {
  int looked_into = 0, on_plates = 0;
  for (int index = 0; index < 4; ++index) {
    const SceneResult r = clutterScene("hollow", index);
    const std::map<int, nlohmann::json> by_k = objectsByK(r);
    int hollow = 0;
    for (const auto& [k, ob] : by_k) {
      const std::string kind = ob["instance"];
      if (kind != "bowl" && kind != "mug" && kind != "plate") continue;
      ++hollow;
      const auto& m = ob["model"];
      // Its pixels in its own frame: those within 0.4 of the rim's radius (a bowl's foot is 0.45 of
      // it or more, a plate's floor 0.6) and below the rim are its inside, seen through the open top.
      Eigen::Matrix4d T;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) T(i, j) = ob["pose"]["object_to_camera"][i][j].get<double>();
      const Eigen::Matrix4d inv = T.inverse();
      const double rim = 0.5 * m["size_m"][1].get<double>(), h = m["size_m"][2].get<double>();
      const double floor = m["floor_m"];
      int inside = 0;
      for (std::size_t i = 0; i < r.cloud.size(); ++i) {
        if (r.labels[i].label != ob["label"].get<std::uint32_t>()) continue;
        const Eigen::Vector4d q = inv * Eigen::Vector4d(r.cloud[i].x, r.cloud[i].y, r.cloud[i].z, 1);
        inside += std::hypot(q.x(), q.y()) < 0.4 * rim && q.z() > floor - 0.004 && q.z() < h - 0.004;
      }
      looked_into += kind != "mug" && inside >= 100;
      const int on = ob["rests_on"];
      if (on == 0) continue;
      ASSERT_EQ(by_k.at(on)["instance"], "plate") << "scene " << index;
      const Foot f = footOf(ob), plate = footOf(by_k.at(on));
      EXPECT_NEAR(f.base, plate.base + by_k.at(on)["model"]["floor_m"].get<double>(), 1e-9) << "on the plate's floor";
      ++on_plates;
    }
    EXPECT_GE(hollow, 1) << "scene " << index;
  }
  EXPECT_GE(looked_into, 2) << "bowls and plates are seen into";
  EXPECT_GE(on_plates, 1);
}

TEST(ClutterScenes, DeterministicBySeedWhateverTheJobs) {
  const SceneResult a = clutterScene("heaps", 1), b = clutterScene("heaps", 1), c = clutterScene("heaps", 1, 6);
  EXPECT_EQ(a.description, b.description);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    ASSERT_EQ(a.labels[i].label, b.labels[i].label);
    ASSERT_EQ(a.cloud[i].rgba, b.cloud[i].rgba);
  }
  EXPECT_NE(a.description["objects"], c.description["objects"]) << "another seed draws another scene";
  EXPECT_NE(a.description["objects"], clutterScene("heaps", 2).description["objects"]) << "another scene too";
  test::ScratchDir dir;
  for (int jobs : {1, 2}) {
    SceneSetOptions o;
    o.output = dir / ("j" + std::to_string(jobs));
    o.count = 2;
    o.seed = 9;
    o.first_index = 4;
    o.clutter = "background";
    o.jobs = jobs;
    generateScenes(o, {});
  }
  for (const char* f : {"scene_004.pcd", "scene_004_labels.pcd", "scene_005.json", "scene_005.pcd", "scenes.json"})
    EXPECT_EQ(test::readText(dir / "j1" / f), test::readText(dir / "j2" / f)) << f;
}

TEST(ClutterScenes, OptionsNameTheGroup) {
  SceneSetOptions o;
  o.output = "x";
  o.count = 1;
  o.clutter = "piles";
  EXPECT_THROW(o.check(), io::InputError);
  o.clutter = "heaps";
  EXPECT_NO_THROW(o.check());
  o.isolate = true;
  EXPECT_THROW(o.check(), io::InputError);
  o.isolate = false;
  EXPECT_EQ(o.toJson()["clutter"], "heaps");
  EXPECT_FALSE(SceneSetOptions{}.toJson().contains("clutter"));
}

}  // namespace
}  // namespace ccvfh::synth
