#include "describe/surface.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_clouds.hpp"

namespace ccvfh::describe {
namespace {

// A sphere of radius 5 cm, 0.9 m in front of a pinhole camera of focal length f (pixels) and
// image width x height, as an organised cloud: NaN where the ray misses. `crop` keeps only the
// sphere's pixel box, as ccvfh-segment writes an object cut from a frame.
io::LoadedCloud organisedSphere(float f, int width, int height, bool crop) {
  const float R = 0.05f, cz = 0.9f, cx = width / 2.0f, cy = height / 2.0f;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int half = static_cast<int>(std::ceil(f * R / (cz - R))) + 1;
  const int u0 = crop ? static_cast<int>(cx) - half : 0, v0 = crop ? static_cast<int>(cy) - half : 0;
  const int w = crop ? 2 * half + 1 : width, h = crop ? 2 * half + 1 : height;
  io::LoadedCloud c;
  c.cloud.reset(new io::Cloud);
  c.has_color = true;
  c.cloud->is_dense = false;
  for (int v = v0; v < v0 + h; ++v)
    for (int u = u0; u < u0 + w; ++u) {
      const Eigen::Vector3f ray = Eigen::Vector3f((u - cx) / f, (v - cy) / f, 1.0f).normalized();
      const float b = ray.z() * cz, disc = b * b - (cz * cz - R * R);
      pcl::PointXYZRGB q;
      q.r = 200; q.g = 40; q.b = 40;
      if (disc < 0) {
        q.x = q.y = q.z = nan;
      } else {
        const Eigen::Vector3f p = ray * (b - std::sqrt(disc));
        q.x = p.x(); q.y = p.y(); q.z = p.z();
        ++c.finite_points;
      }
      c.cloud->push_back(q);
    }
  // push_back leaves a cloud of height 1: organise it only now.
  c.cloud->width = static_cast<std::uint32_t>(w);
  c.cloud->height = static_cast<std::uint32_t>(h);
  return c;
}

TEST(Surface, OrganisedCloudIsItsOwnPixelGridWithTheCamerasFocalLength) {
  for (float f : {285.17f, 570.34f, 1050.0f}) {
    const io::LoadedCloud c = organisedSphere(f, 640, 480, true);
    const Surface s = finiteSurface(c);
    ASSERT_TRUE(s.hasPixels());
    ASSERT_EQ(s.points.size(), c.finite_points);
    EXPECT_NEAR(s.focal_pixels, f, f * 1e-3) << "f " << f;
    // Each finite point keeps its column and row in the crop.
    std::size_t k = 0;
    for (std::size_t i = 0; i < c.cloud->size(); ++i) {
      if (!std::isfinite((*c.cloud)[i].z)) continue;
      EXPECT_EQ(s.pixel_x[k], static_cast<std::int32_t>(i % c.cloud->width));
      EXPECT_EQ(s.pixel_y[k], static_cast<std::int32_t>(i / c.cloud->width));
      ++k;
    }
    EXPECT_EQ(chooseMode(s, true), NeighbourSearch::Mode::kPixel);
    EXPECT_FALSE(finiteSurface(c, false).hasPixels());
  }
}

TEST(Surface, UnorganisedCloudHasNoPixelsAndAnUndeterminedFocalFallsBack) {
  io::LoadedCloud c = organisedSphere(570.34f, 640, 480, true);
  c.cloud->width = static_cast<std::uint32_t>(c.cloud->size());
  c.cloud->height = 1;
  EXPECT_FALSE(finiteSurface(c).hasPixels());

  // Two points on one pixel: nothing to fit.
  Surface one;
  one.points = {Eigen::Vector3f(0.0f, 0.0f, 1.0f), Eigen::Vector3f(0.0f, 0.0f, 2.0f)};
  one.pixel_x = {3, 3};
  one.pixel_y = {4, 4};
  EXPECT_EQ(fitFocalPixels(one, 123.0f), 123.0f);
  // A grid that is no camera image (pixel order against the points'): refused.
  one.pixel_x = {3, 9};
  one.points[1] = Eigen::Vector3f(-0.5f, 0.0f, 1.0f);
  EXPECT_EQ(fitFocalPixels(one, 123.0f), 123.0f);
}

TEST(Surface, NormalsOnAnOrganisedObjectAgreeWithExactOnes) {
  // Half-size Kinect frame, as the segment tests render: f = 285, so the pixel window must be
  // half as wide as at 640 x 480 for the same 2 cm.
  for (bool crop : {true, false}) {
    const io::LoadedCloud c = organisedSphere(285.17f, 320, 240, crop);
    const Surface s = finiteSurface(c);
    ASSERT_TRUE(s.hasPixels());
    const testdata::NormalAgreement a = testdata::pixelVsExactNormals(s, 0.02f);
    EXPECT_GT(a.both, s.points.size() * 9 / 10) << "crop " << crop;
    EXPECT_GT(a.good, a.both * 95 / 100) << "crop " << crop;
  }
}

TEST(Surface, NormalsOfASubsetCopiedFromEveryPointsAreTheOnesEstimatedAgain) {
  const io::LoadedCloud c = organisedSphere(570.34f, 640, 480, true);
  const Surface s = finiteSurface(c);
  const SurfaceNormals all = estimateNormals(s, {}, 0.02f, NeighbourSearch::Mode::kPixel);
  ASSERT_EQ(all.pixel_radius, 0.02f);
  // A subset with holes in it: some windows lose neighbours, the others keep all of theirs.
  std::vector<std::uint8_t> active(s.points.size(), 0);
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = s.pixel_x[i] % 7 != 0;
  const SurfaceNormals again = estimateNormals(s, active, 0.02f, NeighbourSearch::Mode::kPixel);
  const SurfaceNormals copied = estimateNormals(s, active, 0.02f, NeighbourSearch::Mode::kPixel, &all);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    ASSERT_EQ(again.finite(i), copied.finite(i)) << i;
    if (!again.finite(i)) continue;
    EXPECT_EQ(again.curvature[i], copied.curvature[i]) << i;
    EXPECT_EQ(again.normal[i], copied.normal[i]) << i;
  }
  // Two points on one pixel, or the grid search: nothing to copy from.
  Surface twice = s;
  twice.points.push_back(s.points[0] * 1.01f);
  twice.pixel_x.push_back(s.pixel_x[0]);
  twice.pixel_y.push_back(s.pixel_y[0]);
  EXPECT_EQ(estimateNormals(twice, {}, 0.02f, NeighbourSearch::Mode::kPixel).pixel_radius, 0.0f);
  EXPECT_EQ(estimateNormals(s, {}, 0.02f, NeighbourSearch::Mode::kGrid).pixel_radius, 0.0f);
}

TEST(Surface, VisitUnlessGivesTheVisitedPointsThatAreNotSkippedInTheirOrder) {
  const io::LoadedCloud c = organisedSphere(570.34f, 640, 480, true);
  const Surface s = finiteSurface(c);
  for (const auto mode : {NeighbourSearch::Mode::kPixel, NeighbourSearch::Mode::kGrid}) {
    const NeighbourSearch search(s, {}, 0.015f, mode);
    auto skip = [](std::uint32_t j) { return j % 3 == 1; };
    for (std::size_t i = 0; i < s.points.size(); i += 17) {
      std::vector<std::uint32_t> all, kept;
      search.find(i, all);
      search.visitUnless(i, skip, [&](std::uint32_t j, const Eigen::Vector3f& q) {
        EXPECT_EQ(q, s.points[j]);
        kept.push_back(j);
      });
      std::vector<std::uint32_t> expected;
      for (const std::uint32_t j : all)
        if (!skip(j)) expected.push_back(j);
      ASSERT_FALSE(all.empty());
      EXPECT_EQ(kept, expected) << "point " << i;
    }
  }
}

}  // namespace
}  // namespace ccvfh::describe
