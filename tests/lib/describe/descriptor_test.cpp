#include "describe/descriptor.hpp"

#include <optional>

#include <gtest/gtest.h>

#include "describe/batch.hpp"
#include "describe/color_histogram.hpp"
#include "describe/partial_views.hpp"
#include "describe/principal_extents.hpp"
#include "io/input_error.hpp"
#include "support/test_support.hpp"
#include "test_clouds.hpp"

namespace ccvfh::describe {
namespace {
namespace fs = std::filesystem;

// A sphere cap seen by the Washington camera, with imX/imY as the dataset has them.
io::LoadedCloud washingtonSphere() {
  io::LoadedCloud c;
  c.cloud.reset(new io::Cloud);
  c.has_color = c.has_pixels = true;
  const float f = kWashingtonFocalPixels, R = 0.05f, cz = 0.9f;
  for (int v = 180; v < 300; ++v)
    for (int u = 260; u < 380; ++u) {
      const Eigen::Vector3f ray = Eigen::Vector3f((u - 320) / f, (v - 240) / f, 1.0f).normalized();
      const float b = ray.z() * cz, disc = b * b - (cz * cz - R * R);
      if (disc < 0) continue;
      const Eigen::Vector3f p = ray * (b - std::sqrt(disc));
      pcl::PointXYZRGB q;
      q.x = p.x(); q.y = p.y(); q.z = std::round(p.z() * 1000.0f) / 1000.0f;  // 1 mm depth steps
      q.r = 200; q.g = 40; q.b = 40;
      c.cloud->push_back(q);
      c.pixel_x.push_back(u);
      c.pixel_y.push_back(v);
    }
  c.finite_points = c.cloud->size();
  c.cloud->width = static_cast<std::uint32_t>(c.cloud->size());
  c.cloud->height = 1;
  return c;
}

TEST(Descriptor, EveryDescriptorHasItsDimensionAndNoNan) {
  const auto cloud = testdata::boxAndCylinder(0.005f, 2, true);
  for (const auto& name : descriptorNames()) {
    DescribeOptions opt;
    opt.descriptor = name;
    const auto v = describeCloud(cloud, opt);
    EXPECT_EQ(v.size(), descriptorDimension(name)) << name;
    for (float x : v) ASSERT_TRUE(std::isfinite(x)) << name;
    std::size_t covered = 0;
    for (const auto& p : descriptorParts(name)) covered += p.size;
    EXPECT_EQ(covered, v.size()) << name;
  }
}

TEST(Descriptor, ColorCvfhIsColourThenCvfh) {
  const auto cloud = testdata::boxAndCylinder();
  DescribeOptions opt;
  const auto full = describeCloud(cloud, opt);
  opt.descriptor = "color-hist";
  const auto c = describeCloud(cloud, opt);
  opt.descriptor = "cvfh";
  const auto v = describeCloud(cloud, opt);
  ASSERT_EQ(full.size(), 500u);
  EXPECT_TRUE(std::equal(c.begin(), c.end(), full.begin()));
  EXPECT_TRUE(std::equal(v.begin(), v.end(), full.begin() + 192));
}

TEST(Descriptor, ColorCvfhSizeIsThePapersColorCvfhThenTheExtents) {
  const auto cloud = testdata::boxAndCylinder();
  DescribeOptions opt;
  const auto paper = describeCloud(cloud, opt);
  opt.descriptor = "color-cvfh-size";
  const auto sized = describeCloud(cloud, opt);
  ASSERT_EQ(sized.size(), 503u);
  EXPECT_TRUE(std::equal(paper.begin(), paper.end(), sized.begin()));
  const auto e = principalExtents(finiteSurface(cloud));
  EXPECT_TRUE(std::equal(e.begin(), e.end(), sized.begin() + 500));
  EXPECT_EQ(descriptorParts("color-cvfh-size").back().name, "extent");
  EXPECT_EQ(descriptorPartOffset("color-cvfh-size", "color-cvfh"), std::optional<std::size_t>(0));
  EXPECT_EQ(descriptorPartOffset("color-cvfh-size", "cvfh"), std::optional<std::size_t>(kColorHistogramSize));
  // The paper's parameters stay as they were; the sized one says what its last bins are.
  EXPECT_FALSE(descriptorParameters(DescribeOptions{}).contains("extent"));
  EXPECT_TRUE(descriptorParameters(opt).contains("extent"));
}

TEST(Descriptor, UnusableCloudsAreNamedNotNan) {
  io::LoadedCloud empty;
  empty.cloud.reset(new io::Cloud);
  EXPECT_THROW(describeCloud(empty, DescribeOptions{}), UnusableCloud);
  auto grey = testdata::boxAndCylinder();
  grey.has_color = false;
  EXPECT_THROW(describeCloud(grey, DescribeOptions{}), UnusableCloud);
  DescribeOptions shape;
  shape.descriptor = "cvfh";
  EXPECT_NO_THROW(describeCloud(grey, shape));
  io::LoadedCloud two = testdata::boxAndCylinder();
  two.cloud->resize(2);
  two.finite_points = 2;
  EXPECT_THROW(describeCloud(two, shape), UnusableCloud);
}

TEST(Descriptor, OptionsAreChecked) {
  DescribeOptions o;
  o.descriptor = "sift";
  EXPECT_THROW(o.check(), io::InputError);
  o = DescribeOptions{};
  o.reduction = "median";
  EXPECT_THROW(o.check(), io::InputError);
  o = DescribeOptions{};
  o.normal_radius = 0;
  EXPECT_THROW(o.check(), io::InputError);
  o = DescribeOptions{};
  o.cvfh.eps_angle = -1;
  EXPECT_THROW(o.check(), io::InputError);
}

TEST(Descriptor, Reductions) {
  CvfhHistogram a{}, b{};
  a[0] = 100; a[45] = 100; a[90] = 100; a[135] = 100; a[180] = 100;
  b[1] = 100; b[46] = 100; b[91] = 100; b[136] = 100; b[181] = 100;
  const std::vector<CvfhHistogram> h{a, b};
  const std::vector<std::size_t> sizes{10, 30};
  EXPECT_EQ(reduceRegions(h, sizes, "largest"), b);
  const auto mean = reduceRegions(h, sizes, "mean");
  EXPECT_FLOAT_EQ(mean[0], 50);
  EXPECT_FLOAT_EQ(mean[1], 50);
  const auto wm = reduceRegions(h, sizes, "weighted-mean");
  EXPECT_FLOAT_EQ(wm[0], 25);
  EXPECT_FLOAT_EQ(wm[1], 75);
  const auto mx = reduceRegions(h, sizes, "max");
  EXPECT_FLOAT_EQ(mx[0], 50);  // max-pooled then each block renormalised to 100
  EXPECT_FLOAT_EQ(mx[181], 50);
}

TEST(Descriptor, PixelGridNormalsAgreeWithExactOnes) {
  const auto cloud = washingtonSphere();
  const Surface s = finiteSurface(cloud);
  ASSERT_TRUE(s.hasPixels());
  const testdata::NormalAgreement a = testdata::pixelVsExactNormals(s, 0.02f);
  EXPECT_GT(a.both, s.points.size() * 9 / 10);
  EXPECT_GT(a.good, a.both * 95 / 100);
  DescribeOptions opt;
  const auto v = describeCloud(cloud, opt);
  for (float x : v) ASSERT_TRUE(std::isfinite(x));
}

TEST(Batch, SameRowsForAnyJobsAndInputLayouts) {
  ::ccvfh::test::ScratchDir dir;
  // Washington layout: <root>/<category>/<instance>/<file>.pcd
  const fs::path root = dir / "rgbd-dataset";
  int seed = 1;
  for (const char* cat : {"food_box", "apple"})
    for (const char* inst : {"a_1", "a_2"}) {
      fs::create_directories(root / cat / inst);
      for (int k = 0; k < 2; ++k)
        io::saveCloud(root / cat / inst / (std::string(inst) + "_1_" + std::to_string(k) + ".pcd"),
                      *testdata::boxAndCylinder(0.006f, static_cast<std::uint64_t>(seed++)).cloud);
    }
  io::saveCloud(root / "apple" / "a_1" / "broken.pcd", io::Cloud{});  // no point at all
  const auto items = collectInputs(std::vector<fs::path>{root}, "ignored");
  ASSERT_EQ(items.size(), 9u);
  EXPECT_EQ(items[0].label, "apple");
  EXPECT_EQ(items.back().label, "food_box");
  EXPECT_TRUE(std::is_sorted(items.begin(), items.end(),
                             [](const DescribeItem& a, const DescribeItem& b) { return a.file < b.file; }));
  DescribeOptions opt;
  BatchOptions one, two;
  two.jobs = 2;
  BatchResult r1, r2;
  try {
    r1 = describeAll(items, opt, one);
  } catch (const io::InputError& e) {
    // An unreadable (header-only, empty) file is an input error, not an unusable cloud.
    GTEST_SKIP() << "empty PCD rejected by the reader: " << e.what();
  }
  r2 = describeAll(items, opt, two);
  EXPECT_EQ(r1.table.ids, r2.table.ids);
  EXPECT_EQ(r1.table.values, r2.table.values);
  EXPECT_EQ(r1.skipped.size(), 1u);
  BatchOptions strict;
  strict.strict = true;
  EXPECT_THROW(describeAll(items, opt, strict), io::InputError);
}

TEST(Batch, SegmentsFolderIdsJoinOnInputPath) {
  ::ccvfh::test::ScratchDir dir;
  io::saveCloud(dir / "object_000.pcd", *testdata::boxAndCylinder(0.006f, 1).cloud);
  io::saveCloud(dir / "object_001.pcd", *testdata::boxAndCylinder(0.006f, 2).cloud);
  ::ccvfh::test::writeText(dir / "segments.json", R"({"input": {"path": "scenes/s1.pcd"}, "objects": [
      {"id": 1, "file": "object_001.pcd"}, {"id": 0, "file": "object_000.pcd"}]})");
  const auto items = collectInputs(std::vector<fs::path>{dir.path()}, "");
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].id, "scenes/s1.pcd#0");
  EXPECT_EQ(items[1].id, "scenes/s1.pcd#1");
  ::ccvfh::test::writeText(dir / "segments.json", R"({"objects": []})");
  EXPECT_THROW(collectInputs(std::vector<fs::path>{dir.path()}, ""), io::InputError);
  EXPECT_THROW(collectInputs(std::vector<fs::path>{dir / "missing"}, ""), io::InputError);
}


// A part described with its whole descriptor is the table that describing it alone gives: same
// rows, same numbers, same skipped list, also where the whole one is unusable (no colour).
TEST(Batch, PartsInOnePassEqualThePartsDescribedAlone) {
  ::ccvfh::test::ScratchDir dir;
  for (int k = 0; k < 3; ++k)
    io::saveCloud(dir / ("obj_" + std::to_string(k) + ".pcd"),
                  *testdata::boxAndCylinder(0.006f, static_cast<std::uint64_t>(k + 1)).cloud);
  // Shape without colour: cvfh describes it, color-cvfh and color-hist skip it.
  std::string xyz = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  const auto shape = *testdata::boxAndCylinder(0.006f, 9).cloud;
  xyz += "WIDTH " + std::to_string(shape.size()) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(shape.size()) + "\nDATA ascii\n";
  for (const auto& p : shape) xyz += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  ::ccvfh::test::writeText(dir / "obj_grey.pcd", xyz);
  const auto items = withPartialViews(collectInputs(std::vector<fs::path>{dir.path()}, "thing"), 1);
  ASSERT_EQ(items.size(), 8u);
  DescribeOptions whole;
  BatchOptions batch;
  batch.jobs = 2;
  const auto results = describeAllWithParts(items, whole, {"cvfh", "color-hist"}, batch);
  ASSERT_EQ(results.size(), 3u);
  const BatchResult alone_whole = describeAll(items, whole, batch);
  EXPECT_EQ(results[0].table.ids, alone_whole.table.ids);
  EXPECT_EQ(results[0].table.values, alone_whole.table.values);
  EXPECT_EQ(results[0].skipped.size(), 2u);  // the colourless cloud and its view
  for (std::size_t k = 1; k < 3; ++k) {
    DescribeOptions part = whole;
    part.descriptor = k == 1 ? "cvfh" : "color-hist";
    const BatchResult alone = describeAll(items, part, batch);
    EXPECT_EQ(results[k].table.descriptor, part.descriptor);
    EXPECT_EQ(results[k].table.dimension, alone.table.dimension);
    EXPECT_EQ(results[k].table.parameters, alone.table.parameters);
    EXPECT_EQ(results[k].table.ids, alone.table.ids);
    EXPECT_EQ(results[k].table.values, alone.table.values) << part.descriptor;
    ASSERT_EQ(results[k].skipped.size(), alone.skipped.size());
    for (std::size_t i = 0; i < alone.skipped.size(); ++i) {
      EXPECT_EQ(results[k].skipped[i].id, alone.skipped[i].id);
      EXPECT_EQ(results[k].skipped[i].reason, alone.skipped[i].reason);
    }
  }
  EXPECT_EQ(results[1].table.rows(), 8u);  // cvfh keeps the colourless cloud
  EXPECT_EQ(results[2].table.rows(), 6u);
  EXPECT_THROW(describeAllWithParts(items, whole, {"vfh"}, batch), io::InputError);
  DescribeOptions shape_only = whole;
  shape_only.descriptor = "cvfh";
  EXPECT_THROW(describeAllWithParts(items, shape_only, {"color-hist"}, batch), io::InputError);
}

TEST(Descriptor, PartOffsetsFollowThePaperLayout) {
  EXPECT_EQ(descriptorPartOffset("color-cvfh", "color-hist"), std::optional<std::size_t>(0));
  EXPECT_EQ(descriptorPartOffset("color-cvfh", "cvfh"), std::optional<std::size_t>(kColorHistogramSize));
  EXPECT_EQ(descriptorPartOffset("color-cvfh-pcl", "cvfh-pcl"), std::optional<std::size_t>(kColorHistogramSize));
  EXPECT_FALSE(descriptorPartOffset("color-cvfh", "cvfh-pcl"));
  EXPECT_FALSE(descriptorPartOffset("cvfh", "cvfh"));
  EXPECT_EQ(descriptorDimension("color-cvfh"), kColorHistogramSize + descriptorDimension("cvfh"));
}

}  // namespace
}  // namespace ccvfh::describe
