#include "synth/object_set.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "io/cloud_io.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "support/test_support.hpp"

namespace ccvfh::synth {
namespace {
namespace fs = std::filesystem;

std::map<std::string, std::string> readTree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = test::readText(e.path());
  return files;
}

ObjectSetOptions small(const fs::path& out) {
  ObjectSetOptions o;
  o.output = out;
  o.seed = 7;
  o.categories = {"apple", "food_box"};
  o.frames_per_video = 1;
  o.max_instances = 2;
  return o;
}

// The cropped form holds the same captures: per frame the same pixels, colours and, through the
// camera.json it writes (the renderer's 570.3422 px), the same points, bit for bit.
TEST(ObjectSet, TheCropFormHoldsTheSameCapturesAsThePointClouds) {
  test::ScratchDir dir;
  ObjectSetOptions pcd = small(dir / "pcd"), crop = small(dir / "crop");
  crop.form = "crop";
  generateObjectSet(pcd);
  generateObjectSet(crop);
  EXPECT_EQ(io::readJsonFile(dir / "crop" / "objects.json")["options"]["form"], "crop");
  EXPECT_FALSE(fs::exists(dir / "pcd" / "camera.json"));
  io::LoadOptions load;
  load.camera = io::readCameraIntrinsics(dir / "crop" / "camera.json");
  EXPECT_EQ(load.camera.fx, 570.3422);
  EXPECT_EQ(load.camera.width, 640u);
  std::size_t frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "pcd" / "rgbd-dataset")) {
    if (e.path().extension() != ".pcd") continue;
    const fs::path twin = dir / "crop" / fs::relative(e.path().parent_path(), dir / "pcd") / (e.path().stem().string() + "_crop.png");
    const io::LoadedCloud a = io::loadCloud(e.path()), b = io::loadCloud(twin, load);
    ASSERT_EQ(b.format, "washington-crop");
    ASSERT_EQ(a.cloud->size(), b.cloud->size()) << twin;
    EXPECT_EQ(a.pixel_x, b.pixel_x) << twin;
    EXPECT_EQ(a.pixel_y, b.pixel_y) << twin;
    for (std::size_t i = 0; i < a.cloud->size(); ++i) {
      const auto &p = (*a.cloud)[i], &q = (*b.cloud)[i];
      ASSERT_EQ(p.z, q.z) << twin << " point " << i;
      ASSERT_EQ(p.x, q.x) << twin << " point " << i;
      ASSERT_EQ(p.y, q.y) << twin << " point " << i;
      ASSERT_TRUE(p.r == q.r && p.g == q.g && p.b == q.b) << twin << " point " << i;
    }
    ++frames;
  }
  EXPECT_EQ(frames, 12u);
}

TEST(ObjectSet, DefaultPlanGivesThePapersCloudCounts) {
  ObjectSetOptions o;
  o.output = "unused";
  const auto models = selectModels(o);
  const auto plans = planCaptures(o, models);
  std::map<std::string, int> per_category;
  std::set<int> videos;
  for (const auto& p : plans) {
    ++per_category[models[p.model].category];
    videos.insert(p.video);
  }
  ASSERT_EQ(per_category.size(), 6u);
  for (const auto& [cat, n] : per_category) EXPECT_EQ(n, 840) << cat;
  EXPECT_EQ(videos, (std::set<int>{1, 2, 4}));
  std::map<std::string, std::set<std::string>> instances;
  for (const auto& m : models) instances[m.category].insert(m.instance);
  EXPECT_EQ(instances["apple"].size(), 5u);
  EXPECT_EQ(instances["tomato"].size(), 8u);
  EXPECT_EQ(instances["food_box"].size(), 12u);
  EXPECT_EQ(plans.front().relative_path, fs::path("rgbd-dataset/apple/apple_1/apple_1_1_1.pcd"));

  o.set = "table2";
  const auto m2 = selectModels(o);
  std::map<std::string, int> per_class;
  for (const auto& p : planCaptures(o, m2)) ++per_class[m2[p.model].category];
  EXPECT_EQ(per_class, (std::map<std::string, int>{{"ball", 100}, {"bottle0", 100}, {"cup", 100}, {"others", 45}}));
}

TEST(ObjectSet, SameSeedGivesByteIdenticalFilesWhateverTheJobs) {
  test::ScratchDir dir;
  ObjectSetOptions a = small(dir / "a"), b = small(dir / "b");
  a.jobs = 1;
  b.jobs = 3;
  const auto sum = generateObjectSet(a);
  generateObjectSet(b);
  EXPECT_EQ(sum.clouds, 12u);
  const auto ta = readTree(a.output), tb = readTree(b.output);
  EXPECT_EQ(ta.size(), 13u);  // 12 clouds + objects.json
  EXPECT_TRUE(ta == tb);
  ObjectSetOptions c = small(dir / "c");
  c.seed = 8;
  generateObjectSet(c);
  EXPECT_NE(readTree(c.output).begin()->second, ta.begin()->second);
}

TEST(ObjectSet, WritesTheWashingtonLayoutThatTheReaderLoads) {
  test::ScratchDir dir;
  ObjectSetOptions o = small(dir / "set");
  o.set = "table2";
  o.categories = {};
  o.max_instances = 0;
  generateObjectSet(o);
  const fs::path root = o.output / "rgbd-dataset";
  for (const char* p : {"bottle0/bottle0/bottle0_1_1.pcd", "cup/cup/cup_2_1.pcd", "ball/ball/ball_4_1.pcd",
                        "others/bottle1/bottle1_1_1.pcd", "others/bottle2/bottle2_2_1.pcd", "others/box/box_4_1.pcd"}) {
    ASSERT_TRUE(fs::exists(root / p)) << p;
    const io::LoadedCloud lc = io::loadCloud(root / p);
    EXPECT_EQ(lc.format, "washington-pcd");
    EXPECT_TRUE(lc.has_color);
    EXPECT_GT(lc.finite_points, 300u) << p;
    EXPECT_EQ(lc.finite_points, lc.cloud->size());
  }
  const auto manifest = io::readJsonFile(o.output / "objects.json");
  EXPECT_EQ(manifest["clouds"], 18);
  EXPECT_EQ(manifest["instances"].size(), 6u);
}

TEST(ObjectSet, OptionsAreChecked) {
  ObjectSetOptions o;
  EXPECT_THROW(o.check(), io::InputError);  // no output
  o.output = "x";
  EXPECT_NO_THROW(o.check());
  o.set = "table3";
  EXPECT_THROW(o.check(), io::InputError);
  o.set = "table1";
  o.categories = {"bottle0"};
  EXPECT_THROW(o.check(), io::InputError);
  o.categories = {};
  o.jobs = -1;
  EXPECT_THROW(o.check(), io::InputError);
  o.jobs = 0;
  o.lighting = "studio";
  EXPECT_THROW(o.check(), io::InputError);
  o.lighting = "scene";
  EXPECT_NO_THROW(o.check());
  for (std::array<double, 2> d : {std::array<double, 2>{0.9, 0.62}, {0.1, 0.9}, {0.62, 4.0}}) {
    o.capture_distance = d;
    EXPECT_THROW(o.check(), io::InputError) << d[0] << " " << d[1];
  }
  o.capture_distance = {1.0, 1.0};
  EXPECT_NO_THROW(o.check());
}

// --capture-distance: the same objects filmed from farther away; the default set unchanged.
TEST(ObjectSet, CaptureDistanceMovesTheCamera) {
  test::ScratchDir dir;
  ObjectSetOptions a = small(dir / "near"), b = small(dir / "far");
  b.capture_distance = {1.2, 1.25};
  generateObjectSet(a);
  generateObjectSet(b);
  const auto ta = readTree(a.output / "rgbd-dataset");
  std::size_t compared = 0;
  for (const auto& [name, text] : ta) {
    if (name.size() < 4 || name.compare(name.size() - 4, 4, ".pcd") != 0) continue;
    auto meanDepth = [&](const std::filesystem::path& p) {
      const io::LoadedCloud c = io::loadCloud(p);
      double z = 0;
      for (const auto& q : *c.cloud) z += q.z;
      return z / static_cast<double>(c.cloud->size());
    };
    // Default 0.62-0.9 m (plus up to 0.1 m for the largest objects) against at least 1.2 m.
    EXPECT_LT(meanDepth(a.output / "rgbd-dataset" / name) + 0.2, meanDepth(b.output / "rgbd-dataset" / name)) << name;
    ++compared;
  }
  EXPECT_GT(compared, 0u);
  EXPECT_FALSE(a.toJson().contains("capture_distance"));
  EXPECT_EQ(b.toJson()["capture_distance"][0].get<double>(), 1.2);
}

// --lighting scene: the same objects, poses and cameras, another light; the default set unchanged.
TEST(ObjectSet, SceneLightingChangesTheColoursOnly) {
  test::ScratchDir dir;
  ObjectSetOptions a = small(dir / "turntable"), b = small(dir / "scene");
  b.lighting = "scene";
  generateObjectSet(a);
  generateObjectSet(b);
  const auto ta = readTree(a.output / "rgbd-dataset"), tb = readTree(b.output / "rgbd-dataset");
  ASSERT_EQ(ta.size(), tb.size());
  std::size_t compared = 0, colour_differs = 0;
  for (const auto& [name, text] : ta) {
    if (name.size() < 4 || name.compare(name.size() - 4, 4, ".pcd") != 0) continue;
    const io::LoadedCloud ca = io::loadCloud(a.output / "rgbd-dataset" / name);
    const io::LoadedCloud cb = io::loadCloud(b.output / "rgbd-dataset" / name);
    ASSERT_EQ(ca.cloud->size(), cb.cloud->size()) << name;  // the same geometry: same camera and pose
    bool differs = false;
    for (std::size_t i = 0; i < ca.cloud->size(); ++i) {
      const auto &p = (*ca.cloud)[i], &q = (*cb.cloud)[i];
      ASSERT_EQ(p.x, q.x) << name;
      ASSERT_EQ(p.z, q.z) << name;
      differs = differs || p.rgb != q.rgb;
    }
    ++compared;
    colour_differs += differs;
  }
  EXPECT_GT(compared, 0u);
  EXPECT_EQ(colour_differs, compared);
  EXPECT_FALSE(a.toJson().contains("lighting"));
  EXPECT_EQ(b.toJson()["lighting"], "scene");
}

}  // namespace
}  // namespace ccvfh::synth
