// Which parts stand on the support (support_surface.hpp): what goes on below the table top stands
// behind the table (a ray-cast frame of a table, a box on it and a wall behind the table's back
// edge, seen from above), and what stands at the table's height beyond its outline is on it unless
// it is seen past the table (points placed by hand); the answers are known from the geometry.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "segment/support_surface.hpp"

namespace ccvfh::segment {
namespace {

// World: x right, y away from the camera, z up; the table top is z = 0 over x in [-2, 2] (wider
// than the view) and y in [-0.2, 0.8]; nothing is seen below it but the wall (the floor gives no
// return).
struct WallScene {
  io::Cloud cloud;
  Eigen::Vector4f plane;  // the table's, in the optical frame, towards the camera
  std::vector<int> box, wall, table;
};

enum Hit { kNone, kTable, kBox, kWall };

// 320x240, f = 285, the camera 0.6 m above the table and 0.4 m in front of it, pitched down by 35
// degrees; the box is 20 x 10 x 10 cm; the wall's plane is y = wall_y, from z = -0.75 to 1.5.
WallScene renderWallScene(float wall_y) {
  const int w = 320, h = 240;
  const float f = 285.0f, cx = 160.0f, cy = 120.0f, pitch = 35.0f * static_cast<float>(M_PI) / 180.0f;
  const Eigen::Vector3f c(0, -0.4f, 0.6f);
  const Eigen::Vector3f xc(1, 0, 0), zc(0, std::cos(pitch), -std::sin(pitch));
  const Eigen::Vector3f yc = zc.cross(xc);  // down in the image
  const Eigen::Vector3f box_min(-0.1f, 0.3f, 0), box_max(0.1f, 0.4f, 0.1f);
  WallScene s;
  s.cloud.width = w;
  s.cloud.height = h;
  s.cloud.resize(static_cast<std::size_t>(w) * h);
  const Eigen::Vector3f up(0, 0, 1);
  const Eigen::Vector3f n(xc.dot(up), yc.dot(up), zc.dot(up));
  s.plane << n, c.z();  // the camera is c.z() above the table top
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f d = xc * ((u - cx) / f) + yc * ((v - cy) / f) + zc;
      float best = std::numeric_limits<float>::infinity();
      Hit hit = kNone;
      if (d.z() < 0) {
        const float t = -c.z() / d.z();
        const Eigen::Vector3f p = c + t * d;
        if (std::abs(p.x()) <= 2.0f && p.y() >= -0.2f && p.y() <= 0.8f) best = t, hit = kTable;
      }
      float t0 = 0, t1 = std::numeric_limits<float>::infinity();  // slabs of the box
      for (int a = 0; a < 3; ++a) {
        const float lo = (box_min[a] - c[a]) / d[a], hi = (box_max[a] - c[a]) / d[a];
        t0 = std::max(t0, std::min(lo, hi));
        t1 = std::min(t1, std::max(lo, hi));
      }
      if (t0 <= t1 && t0 < best) best = t0, hit = kBox;
      if (d.y() > 0) {
        const float t = (wall_y - c.y()) / d.y();
        const Eigen::Vector3f p = c + t * d;
        if (t < best && p.z() >= -0.75f && p.z() <= 1.5f) best = t, hit = kWall;
      }
      auto& q = s.cloud[static_cast<std::size_t>(v) * w + u];
      if (hit == kNone) {
        q.x = q.y = q.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const Eigen::Vector3f p = c + best * d - c;
      q.x = p.dot(xc), q.y = p.dot(yc), q.z = p.dot(zc);
      const int i = v * w + u;
      const float height = s.plane.head<3>().dot(q.getVector3fMap()) + s.plane[3];
      if (hit == kTable) s.table.push_back(i);
      else if (height > 0.008f) (hit == kBox ? s.box : s.wall).push_back(i);  // what is kept above the table
    }
  return s;
}

TEST(SupportSurface, AWallBehindTheTableGoesOnBelowItsTopAndABoxOnItDoesNot) {
  const WallScene s = renderWallScene(0.9f);  // 10 cm behind the back edge: the sensor sees past it
  ASSERT_GT(s.box.size(), 300u);
  ASSERT_GT(s.wall.size(), 300u);
  EXPECT_EQ(reachesBelowSupport(s.cloud, s.box, s.plane, 0.02f, 40), 0.0f);
  // Every column of the wall that is not behind the box shows it going down past the table's edge.
  EXPECT_GT(reachesBelowSupport(s.cloud, s.wall, s.plane, 0.02f, 40), 0.7f);
  // Within too few pixels it has not reached 2 cm below the table yet.
  EXPECT_EQ(reachesBelowSupport(s.cloud, s.wall, s.plane, 0.02f, 1), 0.0f);
}

// One image column seen steeply from above: an object's foot 1 cm above the table, then 25 pixels
// of table top, each a millimetre farther, then the table's edge face going down 3 cm. No step comes
// nearer, but the walk ends on the table: the object does not go on below it.
TEST(SupportSurface, AnObjectNearTheTablesEdgeEndsOnTheTableTopSeenSteeply) {
  io::Cloud column;
  column.width = 1;
  column.height = 40;
  column.resize(40);
  const Eigen::Vector4f plane(0, -1, 0, 0.5f);  // y = 0.5 m, towards the camera
  for (int v = 0; v < 40; ++v) {
    auto& q = column[static_cast<std::size_t>(v)];
    q.x = 0;
    if (v == 0) q.y = 0.49f, q.z = 0.7f;
    else if (v <= 25) q.y = 0.5f, q.z = 0.7f + 0.001f * v;
    else q.y = 0.5f + 0.002f * (v - 25), q.z = 0.725f;
  }
  EXPECT_EQ(reachesBelowSupport(column, {0}, plane, 0.02f, 40), 0.0f);
  // With 5 pixels of table top, the walk goes on down the edge's face.
  for (int v = 6; v < 40; ++v) column[static_cast<std::size_t>(v)].y = 0.5f + 0.002f * (v - 5), column[static_cast<std::size_t>(v)].z = 0.705f;
  EXPECT_EQ(reachesBelowSupport(column, {0}, plane, 0.02f, 40), 1.0f);
}

TEST(SupportSurface, AWallFlushWithTheTableShowsNothingBelowIt) {
  // 5 mm behind the back edge the table hides the wall below its top: nothing says it is behind.
  const WallScene s = renderWallScene(0.805f);
  ASSERT_GT(s.wall.size(), 300u);
  EXPECT_EQ(reachesBelowSupport(s.cloud, s.wall, s.plane, 0.02f, 40), 0.0f);
}

TEST(SupportSurface, PartsOnSupportDropsWhatGoesOnBelowTheTableInsideItsOutline) {
  const WallScene s = renderWallScene(0.9f);
  // An outline that holds the wall's foot too, as when the wall crosses the table's band in a
  // strip large enough to count: the outline alone keeps the wall.
  SupportOutline outline;
  outline.plane = s.plane;
  outline.e1 = s.plane.head<3>().unitOrthogonal();
  outline.e2 = s.plane.head<3>().cross(outline.e1);
  outline.hull = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  const auto kept = partsOnSupport(s.cloud, {s.box, s.wall}, outline, 0.02f, 0.032f);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept.front(), s.box);
}

// The table y = 0.5 in the optical frame (the camera 0.5 m above it), its outline the rectangle
// |x| <= 0.3, 1 <= z <= 1.6 seen from above.
SupportOutline rectangleOutline() {
  SupportOutline o;
  o.plane = Eigen::Vector4f(0, -1, 0, 0.5f);
  o.e1 = o.plane.head<3>().unitOrthogonal();
  o.e2 = o.plane.head<3>().cross(o.e1);
  for (const auto& [x, z] : std::vector<std::pair<float, float>>{{-0.3f, 1}, {0.3f, 1}, {0.3f, 1.6f}, {-0.3f, 1.6f}})
    o.hull.emplace_back(o.e1.dot(Eigen::Vector3f(x, 0.5f, z)), o.e2.dot(Eigen::Vector3f(x, 0.5f, z)));
  double area2 = 0;
  for (std::size_t k = 0; k < o.hull.size(); ++k) {
    const auto& a = o.hull[k];
    const auto& b = o.hull[(k + 1) % o.hull.size()];
    area2 += static_cast<double>(a.x()) * b.y() - static_cast<double>(b.x()) * a.y();
  }
  if (area2 < 0) std::reverse(o.hull.begin(), o.hull.end());
  return o;
}

// `rows` rows of 20 points without depth.
io::Cloud emptyRows(int rows) {
  io::Cloud cloud;
  cloud.width = 20;
  cloud.height = static_cast<std::uint32_t>(rows);
  cloud.resize(static_cast<std::size_t>(rows) * 20);
  for (auto& p : cloud) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  return cloud;
}

// Row r of a 20-column cloud over rectangleOutline's table: one part of 20 points rising from
// `foot` to `foot` + 10 cm above the table at (x, z).
std::vector<int> risingPart(io::Cloud& cloud, int r, float x, float z, float foot) {
  std::vector<int> idx;
  for (int k = 0; k < 20; ++k) {
    auto& p = cloud[static_cast<std::size_t>(r) * 20 + k];
    p.x = x, p.y = 0.5f - foot - 0.005f * k, p.z = z;
    idx.push_back(r * 20 + k);
  }
  return idx;
}

TEST(SupportSurface, WhatIsSeenPastTheOutlineIsBehindIt) {
  const SupportOutline o = rectangleOutline();
  EXPECT_TRUE(o.seenPast(Eigen::Vector3f(0, 0.5f, 1.8f)));      // behind the far edge
  EXPECT_TRUE(o.seenPast(Eigen::Vector3f(0, 0.5f, 1.3f)));      // on it
  EXPECT_FALSE(o.seenPast(Eigen::Vector3f(0.6f, 0.5f, 1.2f)));  // beside it: the sight line misses it
  EXPECT_FALSE(o.seenPast(Eigen::Vector3f(0, 0.5f, 0.8f)));     // in front of it
}

TEST(SupportSurface, PartsOnSupportKeepsWhatStandsAtTheTablesHeightWhereTheTableIsNotSeen) {
  const SupportOutline o = rectangleOutline();
  io::Cloud cloud = emptyRows(3);
  const auto beside = risingPart(cloud, 0, 0.6f, 1.2f, 0.01f);  // on the table where it is hidden from view
  const auto behind = risingPart(cloud, 1, 0.0f, 1.8f, 0.01f);  // a sill at the table's height behind it
  const auto above = risingPart(cloud, 2, 0.6f, 1.2f, 0.1f);    // beside it, and 10 cm up: on something else
  const auto kept = partsOnSupport(cloud, {beside, behind, above}, o, 0.02f, 0.032f);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept.front(), beside);
}

// A part that would stand on the table by itself (as `beside` above) but that only step 4's shape
// cut set apart from one that does not (a sill's end, cut from the sill at a crease): one surface,
// it goes with it.
TEST(SupportSurface, PartsOnSupportDropsWhatOnlyAShapeCutSetApartFromAPartItDrops) {
  const SupportOutline o = rectangleOutline();
  io::Cloud cloud = emptyRows(2);
  const auto end = risingPart(cloud, 0, 0.6f, 1.2f, 0.01f);  // on the table where it is hidden from view
  const auto sill = risingPart(cloud, 1, 0.6f, 1.3f, 0.1f);  // beside the table, 10 cm up: on something else
  EXPECT_EQ(partsOnSupport(cloud, {end, sill}, o, 0.02f, 0.032f).size(), 1u);
  const std::vector<std::pair<int, int>> shape_cut{{end.back(), sill.back()}};
  EXPECT_TRUE(partsOnSupport(cloud, {end, sill}, o, 0.02f, 0.032f, shape_cut).empty());
}

}  // namespace
}  // namespace ccvfh::segment
