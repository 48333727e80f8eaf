#include "segment/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "lib/segment/synthetic_scene.hpp"
#include "segment/overlay.hpp"
#include "segment/segments_file.hpp"

namespace ccvfh::segment {
namespace {

// Best IoU of each truth object (label / 10) against the segmentation's objects.
std::map<std::uint32_t, double> bestIou(const test::SyntheticScene& s, const Segmentation& seg) {
  const auto labels = labelCloud(*s.cloud, seg);
  std::map<std::uint32_t, std::size_t> tsize, ssize;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> both;
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    const std::uint32_t t = s.truth[i] >= 20 ? s.truth[i] / 10 : 0, l = labels[i].label;
    if (t) ++tsize[t];
    if (l) ++ssize[l];
    if (t && l) ++both[{t, l}];
  }
  std::map<std::uint32_t, double> best;
  for (const auto& [t, n] : tsize) best[t] = 0;
  for (const auto& [k, n] : both)
    best[k.first] = std::max(best[k.first], double(n) / double(tsize[k.first] + ssize[k.second] - n));
  return best;
}

TEST(Segmentation, OrganisedPathFindsEachObjectOfASyntheticTable) {
  const auto scene = test::defaultScene();
  const Segmentation seg = segmentScene(*scene.cloud, SegmentOptions{});
  EXPECT_EQ(seg.method, "organized");
  ASSERT_TRUE(seg.support);
  EXPECT_GT(seg.support->coefficients[3], 0.0f);  // normal towards the camera
  EXPECT_NEAR(seg.support->coefficients.head<3>().norm(), 1.0f, 1e-4);
  ASSERT_EQ(seg.objects.size(), 3u);
  for (const auto& [obj, iou] : bestIou(scene, seg)) EXPECT_GT(iou, 0.85) << "object " << obj;
  // Ordered by size, geometry consistent with the points.
  for (std::size_t k = 1; k < seg.objects.size(); ++k)
    EXPECT_GE(seg.objects[k - 1].indices.size(), seg.objects[k].indices.size());
  const auto& o = seg.objects[0];
  EXPECT_TRUE((o.centroid.array() >= o.bbox_min.array()).all());
  EXPECT_TRUE((o.centroid.array() <= o.bbox_max.array()).all());
  EXPECT_GE(o.principal_variances[0], o.principal_variances[1]);
  EXPECT_NEAR(o.principal_axes.row(0).norm(), 1.0f, 1e-4);
}

// A shiny or dark surface returns no depth in places (the soda cans of Washington Scenes): a
// 3-pixel stripe without depth down the middle of every object must not cut them in two.
TEST(Segmentation, AStripeWithoutDepthDoesNotCutAnObject) {
  auto scene = test::defaultScene();
  const int w = static_cast<int>(scene.cloud->width);
  std::map<std::uint32_t, std::pair<int, int>> columns;  // per truth object: its first and last column
  for (std::size_t i = 0; i < scene.truth.size(); ++i) {
    if (scene.truth[i] < 20) continue;
    auto& c = columns.try_emplace(scene.truth[i] / 10, w, -1).first->second;
    c.first = std::min(c.first, static_cast<int>(i) % w);
    c.second = std::max(c.second, static_cast<int>(i) % w);
  }
  ASSERT_EQ(columns.size(), 3u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < scene.truth.size(); ++i) {
    if (scene.truth[i] < 20) continue;
    const auto& c = columns[scene.truth[i] / 10];
    const int u = static_cast<int>(i) % w, mid = (c.first + c.second) / 2;
    if (u >= mid - 1 && u < mid + 2) {
      (*scene.cloud)[i].x = (*scene.cloud)[i].y = (*scene.cloud)[i].z = nan;
      scene.truth[i] = 0;  // as mOSD labels a point without depth
    }
  }
  const Segmentation seg = segmentScene(*scene.cloud, SegmentOptions{});
  ASSERT_EQ(seg.objects.size(), 3u);
  for (const auto& [obj, iou] : bestIou(scene, seg)) EXPECT_GT(iou, 0.8) << "object " << obj;
}

TEST(Segmentation, PaperMethodFindsTheSameObjects) {
  const auto scene = test::defaultScene();
  SegmentOptions opt;
  opt.method = "ransac-euclidean";
  const Segmentation seg = segmentScene(*scene.cloud, opt);
  EXPECT_EQ(seg.method, "ransac-euclidean");
  ASSERT_TRUE(seg.support);
  ASSERT_EQ(seg.objects.size(), 3u);
  for (const auto& [obj, iou] : bestIou(scene, seg)) EXPECT_GT(iou, 0.7) << "object " << obj;
}

TEST(Segmentation, SplitsABoxStandingOnABox) {
  const auto scene = test::renderScene(320, 240,
                                       {{0.0f, 0.95f, 0.10f, 0.08f, 0.06f, 0, 200, 30, 30},
                                        {0.0f, 0.95f, 0.05f, 0.04f, 0.10f, 0.06f, 30, 30, 200}},
                                       {}, 0.0005f);
  const Segmentation seg = segmentScene(*scene.cloud, SegmentOptions{});
  ASSERT_EQ(seg.objects.size(), 2u);
  for (const auto& [obj, iou] : bestIou(scene, seg)) EXPECT_GT(iou, 0.7) << "object " << obj;
}

// A wall behind the table that fills more of the frame than the table (Washington table_1, frames
// 1-11, the camera facing the corner): the wall is removed but the support is the table, and the
// box on the table is found. Accepting any plane (--max-support-tilt 180) shows the scene does test
// it: then the wall is the support and the box goes with the table.
TEST(Segmentation, AWallLargerThanTheTableIsNotTheSupport) {
  // The wall 0.75 m along the table fills more of the frame than the table before it.
  const auto scene = test::renderScene(320, 240,
                                       {{0.0f, 0.6f, 0.08f, 0.06f, 0.10f, 0, 200, 30, 30},
                                        {0.0f, 0.8f, 1.5f, 0.05f, 2.0f, 0, 220, 220, 200}},
                                       {}, 0.0005f);
  const float up_cos = std::cos(75.0f * static_cast<float>(M_PI) / 180.0f);
  SegmentOptions any;
  any.max_support_tilt_deg = 180;
  const Segmentation old = segmentScene(*scene.cloud, any);
  ASSERT_TRUE(old.support);
  ASSERT_LT(-old.support->coefficients[1], up_cos) << "the wall must be the largest plane";
  const Segmentation seg = segmentScene(*scene.cloud, SegmentOptions{});
  ASSERT_TRUE(seg.support);
  EXPECT_GT(-seg.support->coefficients[1], up_cos);  // faces up in the image
  ASSERT_EQ(seg.planes.size(), 2u);                  // the table first, then the wall
  EXPECT_LT(-seg.planes[1].coefficients[1], up_cos);
  const auto iou = bestIou(scene, seg);
  ASSERT_FALSE(iou.empty());
  EXPECT_GT(iou.begin()->second, 0.85) << "object " << iou.begin()->first;  // the box, not the wall
}

// A frame stored as only its valid points, in row order (as some mOSD scenes are).
io::Cloud validPointsOnly(const io::Cloud& cloud) {
  io::Cloud flat;
  for (const auto& p : cloud)
    if (std::isfinite(p.z)) flat.push_back(p);
  flat.width = static_cast<std::uint32_t>(flat.size());
  flat.height = 1;
  return flat;
}

TEST(Segmentation, UnorganisedFrameIsPutBackOnItsPixelGrid) {
  const auto scene = test::defaultScene();
  const io::Cloud flat = validPointsOnly(*scene.cloud);
  const Segmentation organised = segmentScene(*scene.cloud, SegmentOptions{});
  const Segmentation seg = segmentScene(flat, SegmentOptions{});
  EXPECT_EQ(seg.method, "organized");
  ASSERT_FALSE(seg.warnings.empty());
  EXPECT_NE(seg.warnings.front().find("pixel rays"), std::string::npos) << seg.warnings.front();
  ASSERT_EQ(seg.objects.size(), organised.objects.size());
  // The same objects, indices now into the flat cloud.
  for (std::size_t k = 0; k < seg.objects.size(); ++k) {
    ASSERT_EQ(seg.objects[k].indices.size(), organised.objects[k].indices.size());
    EXPECT_TRUE(std::is_sorted(seg.objects[k].indices.begin(), seg.objects[k].indices.end()));
    EXPECT_NEAR((seg.objects[k].centroid - organised.objects[k].centroid).norm(), 0.0f, 1e-5f);
  }
}

TEST(Segmentation, UnorganisedInputOffThePixelRaysFallsBackToThePaperMethod) {
  auto scene = test::defaultScene();
  io::Cloud flat = validPointsOnly(*scene.cloud);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> jitter(-0.002f, 0.002f);  // a fused or resampled cloud
  for (auto& p : flat) p.x += jitter(rng);
  const Segmentation seg = segmentScene(flat, SegmentOptions{});
  EXPECT_EQ(seg.method, "ransac-euclidean");
  ASSERT_FALSE(seg.warnings.empty());
  EXPECT_EQ(seg.objects.size(), 3u);
}

TEST(Segmentation, NoFinitePointIsAnInputError) {
  io::Cloud c;
  c.width = 4; c.height = 2;
  c.resize(8);
  for (auto& p : c) p.x = p.y = p.z = NAN;
  EXPECT_THROW(segmentScene(c, SegmentOptions{}), io::InputError);
}

TEST(Segmentation, EmptyTableIsAResultWithAWarning) {
  const auto scene = test::renderScene(160, 120, {}, {}, 0.001f);
  for (const char* method : {"organized", "ransac-euclidean"}) {
    SegmentOptions opt;
    opt.method = method;
    opt.min_plane_inliers = 1000;
    const Segmentation seg = segmentScene(*scene.cloud, opt);
    EXPECT_TRUE(seg.support) << method;
    EXPECT_TRUE(seg.objects.empty()) << method;
    EXPECT_FALSE(seg.warnings.empty()) << method;
  }
}

TEST(Segmentation, SameSeedSameResult) {
  const auto scene = test::defaultScene();
  for (const char* method : {"organized", "ransac-euclidean"}) {
    SegmentOptions opt;
    opt.method = method;
    opt.seed = 7;
    const Segmentation a = segmentScene(*scene.cloud, opt), b = segmentScene(*scene.cloud, opt);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t k = 0; k < a.objects.size(); ++k) EXPECT_EQ(a.objects[k].indices, b.objects[k].indices);
    EXPECT_EQ(a.support->coefficients, b.support->coefficients);
  }
}

TEST(Segmentation, OptionsCheckNamesTheOption) {
  SegmentOptions o;
  o.cluster_tolerance = 0;
  try {
    o.check();
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--cluster-tolerance"), std::string::npos);
  }
  o = SegmentOptions{};
  o.method = "magic";
  EXPECT_THROW(o.check(), io::InputError);
  o = SegmentOptions{};
  o.roi_min[2] = 5;
  EXPECT_THROW(o.check(), io::InputError);
  o = SegmentOptions{};
  o.max_cluster_size = 10;
  EXPECT_THROW(o.check(), io::InputError);
  for (float tilt : {0.0f, -5.0f, 181.0f, std::numeric_limits<float>::quiet_NaN()}) {
    o = SegmentOptions{};
    o.max_support_tilt_deg = tilt;
    try {
      o.check();
      ADD_FAILURE() << tilt;
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--max-support-tilt"), std::string::npos);
    }
  }
  o.max_support_tilt_deg = 180;
  EXPECT_NO_THROW(o.check());
}

TEST(Segmentation, OverlayHasTheFrameSize) {
  const auto scene = test::defaultScene();
  const Segmentation seg = segmentScene(*scene.cloud, SegmentOptions{});
  const cv::Mat img = renderOverlay(*scene.cloud, seg);
  EXPECT_EQ(img.cols, 320);
  EXPECT_EQ(img.rows, 240);
}

}  // namespace
}  // namespace ccvfh::segment
