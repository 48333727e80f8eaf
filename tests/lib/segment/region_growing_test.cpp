// The links of step 4 (region_growing.hpp) at a concave crease between two side faces: cut between
// two objects' colours, and of any colours where the faces do not bend on beyond it; kept where
// the cut would leave a piece smaller than an object (three objects, for a cut by shape alone). A hand-made inside corner (two upright faces of 20 x 10 pixels
// meeting at 90 degrees, or curving on, the corner farthest from the camera), its normals given,
// so the answer is known. The links no crease test can judge (across a hole, or without
// normals) ask the same about colour, on a hand-made flat face.
#include <cmath>
#include <cstdint>
#include <future>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "hand_made_frame.hpp"
#include "lib/segment/synthetic_scene.hpp"
#include "segment/region_growing.hpp"

namespace ccvfh::segment {
namespace {

struct Colour {
  std::uint8_t r, g, b;
};

constexpr int kCols = 40, kRows = 10;

// The parts of the corner, pieces of fewer than `min_part` pixels not being objects. `bent`: the
// faces curve on concavely, 6 degrees a pixel from +-30 at the corner to +-75, as the inside of a
// mug or the root of a handle does, instead of being flat at +-45.
std::vector<std::vector<int>> cornerParts(Colour left, Colour right, std::size_t min_part, bool bent = false) {
  auto s = ccvfh::segment::testing::handMadeFrame(kCols, kRows, 0);
  std::vector<char> keep(static_cast<std::size_t>(kCols) * kRows, 1);
  // The faces' slope dz/dx by column, its normal (sin, 0, -cos) of the slope's angle.
  std::vector<float> angle(kCols), z(kCols);
  for (int u = 0; u < kCols; ++u) {
    const int from_corner = u < kCols / 2 ? kCols / 2 - 1 - u : u - kCols / 2;
    const float deg = bent ? std::min(75.0f, 30.0f + 6.0f * static_cast<float>(from_corner)) : 45.0f;
    angle[u] = (u < kCols / 2 ? deg : -deg) * static_cast<float>(M_PI) / 180.0f;
  }
  z[kCols / 2] = 1.04f;  // the corner, farthest from the camera
  for (int u = kCols / 2 + 1; u < kCols; ++u) z[u] = z[u - 1] + 0.002f * std::tan(angle[u]);
  for (int u = kCols / 2 - 1; u >= 0; --u) z[u] = z[u + 1] - 0.002f * std::tan(angle[u]);
  for (int v = 0; v < kRows; ++v)
    for (int u = 0; u < kCols; ++u) {
      auto& p = s.cloud[static_cast<std::size_t>(v) * kCols + u];
      p.x = 0.002f * static_cast<float>(u - kCols / 2);
      p.y = 0.002f * static_cast<float>(v - kRows / 2);
      p.z = z[u];
      const Colour c = u < kCols / 2 ? left : right;
      p.r = c.r, p.g = c.g, p.b = c.b;
      s.normals.normal.emplace_back(std::sin(angle[u]), 0.0f, -std::cos(angle[u]));
      s.normals.valid_.push_back(1);
    }
  LinkOptions lo;
  lo.concave_cos = std::cos(20.0f * static_cast<float>(M_PI) / 180.0f);
  lo.support_normal = Eigen::Vector3f(0, -1, 0);  // both faces upright: neither faces up
  lo.min_part = min_part;
  return connectedParts(s.cloud, keep, s.normals, lo);
}

// Whether the pixels `margin` columns in from the left and right edges, on the middle row, are in
// one part.
bool sidesJoined(const std::vector<std::vector<int>>& parts, int margin) {
  int left_part = -1, right_part = -1, k = 0;
  for (const auto& part : parts) {
    for (int i : part) {
      if (i == 5 * kCols + margin) left_part = k;
      if (i == 5 * kCols + kCols - 1 - margin) right_part = k;
    }
    ++k;
  }
  EXPECT_GE(left_part, 0);
  return left_part == right_part;
}

// Whether the two faces, away from the corner, are one part.
bool cornerJoined(Colour left, Colour right, std::size_t min_part = 50) {
  return sidesJoined(cornerParts(left, right, min_part), 5);
}

TEST(RegionGrowing, AnUprightCreaseIsCutBetweenTwoObjectsColours) {
  EXPECT_FALSE(cornerJoined({200, 40, 40}, {40, 60, 200}));
}

// The links within the normals' offset of the corner are crease links too: the cut leaves the pixels
// next to the corner as one-pixel strips, each too small to be an object, and each goes back to the
// face of its colour. The two parts are exactly the two faces.
TEST(RegionGrowing, TheCutLeavesTheTwoFacesWhole) {
  const auto parts = cornerParts({200, 40, 40}, {40, 60, 200}, 50);
  ASSERT_EQ(parts.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(parts[k].size(), static_cast<std::size_t>(kCols / 2 * kRows));
    for (int i : parts[k]) EXPECT_EQ(i % kCols < kCols / 2, k == 0) << "pixel " << i;
  }
}

// A face of 200 pixels is not cut off when an object has at least 300: it is no object of its own.
TEST(RegionGrowing, ACutThatLeavesLessThanAnObjectIsNotMade) {
  EXPECT_TRUE(cornerJoined({200, 40, 40}, {40, 60, 200}, 300));
  EXPECT_EQ(cornerParts({200, 40, 40}, {40, 60, 200}, 300).size(), 1u);
}

// Two convex objects side by side in contact meet where their surfaces end, whatever their
// colours: of one colour, 0.03 and 0.10 apart in chromaticity (within what one object's faces and
// print differ by), the faces of one convex object never meet in an inside corner.
TEST(RegionGrowing, AnUprightCreaseIsCutWhereTheSurfacesEndThereWhateverTheColours) {
  EXPECT_FALSE(cornerJoined({200, 40, 40}, {200, 40, 40}));
  EXPECT_FALSE(cornerJoined({200, 40, 40}, {190, 45, 42}));
  EXPECT_FALSE(cornerJoined({200, 40, 40}, {200, 65, 45}));
}

TEST(RegionGrowing, AnUprightCreaseIsNotCutWhereTheSurfaceBendsOnBeyondIt) {
  EXPECT_TRUE(sidesJoined(cornerParts({200, 40, 40}, {200, 40, 40}, 50, true), 5));
  EXPECT_TRUE(sidesJoined(cornerParts({200, 40, 40}, {200, 65, 45}, 50, true), 5));
  // Between two objects' colours the crease is cut all the same.
  EXPECT_FALSE(sidesJoined(cornerParts({200, 40, 40}, {40, 60, 200}, 50, true), 5));
}

// Each face is 200 pixels: cut off by shape alone, a piece must be three objects large (150 with
// objects of 50 pixels, 210 with objects of 70); between two objects' colours, one object large.
TEST(RegionGrowing, APieceThatOnlyItsShapeSetsApartIsThreeObjectsLarge) {
  EXPECT_FALSE(cornerJoined({200, 40, 40}, {200, 40, 40}, 50));
  EXPECT_TRUE(cornerJoined({200, 40, 40}, {200, 40, 40}, 70));
  EXPECT_EQ(cornerParts({200, 40, 40}, {200, 40, 40}, 70).size(), 1u);
  EXPECT_FALSE(cornerJoined({200, 40, 40}, {40, 60, 200}, 70));
}

// Pixels too dark to have a colour (r + g + b 56 and 60) are judged by the shape alone.
TEST(RegionGrowing, PixelsTooDarkToTellAreJudgedByTheShapeAlone) {
  EXPECT_FALSE(cornerJoined({40, 8, 8}, {8, 12, 40}));
  EXPECT_TRUE(sidesJoined(cornerParts({40, 8, 8}, {8, 12, 40}, 50, true), 5));
}

// A flat face towards the camera, left and right halves in two colours, with either a hole of two
// columns between them (`hole`) or normals unknown in the middle 12 columns: links no crease test
// can judge. `ends`, when given, is the colour of the columns either side of the hole, as the
// blend a Kinect's colour image shows where two objects meet. Whether the two halves, away from the
// middle, are one part.
// `hole_rows`: the hole is in the first this many rows only; the others are whole.
bool flatJoined(Colour left, Colour right, bool hole, std::size_t min_part = 50,
                std::optional<Colour> ends = std::nullopt, int hole_rows = kRows) {
  auto s = ccvfh::segment::testing::handMadeFrame(kCols, kRows, 0);
  std::vector<char> keep(static_cast<std::size_t>(kCols) * kRows, 1);
  for (int v = 0; v < kRows; ++v)
    for (int u = 0; u < kCols; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * kCols + u;
      auto& p = s.cloud[i];
      p.x = 0.002f * static_cast<float>(u - kCols / 2);
      p.y = 0.002f * static_cast<float>(v - kRows / 2);
      p.z = 1.0f;
      const bool at_end = u == kCols / 2 - 2 || u == kCols / 2 + 1;
      const Colour c = ends && at_end ? *ends : u < kCols / 2 ? left : right;
      p.r = c.r, p.g = c.g, p.b = c.b;
      const bool in_hole = hole && v < hole_rows && (u == kCols / 2 - 1 || u == kCols / 2);
      if (in_hole) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
      keep[i] = !in_hole;
      s.normals.normal.emplace_back(0.0f, 0.0f, -1.0f);
      s.normals.valid_.push_back(!in_hole && (hole || std::abs(u - kCols / 2) > 6));
    }
  LinkOptions lo;
  lo.support_normal = Eigen::Vector3f(0, -1, 0);
  lo.min_part = min_part;
  return sidesJoined(connectedParts(s.cloud, keep, s.normals, lo), 2);
}

TEST(RegionGrowing, AHoleIsBridgedWithinOneObjectsColoursOnly) {
  EXPECT_TRUE(flatJoined({200, 40, 40}, {200, 40, 40}, true));
  EXPECT_TRUE(flatJoined({200, 40, 40}, {200, 65, 45}, true));  // 0.10 apart: one object's print
  EXPECT_FALSE(flatJoined({200, 40, 40}, {40, 60, 200}, true));
  EXPECT_TRUE(flatJoined({40, 8, 8}, {8, 12, 40}, true));  // too dark to tell
  EXPECT_TRUE(flatJoined({200, 40, 40}, {40, 60, 200}, true, 300));  // a piece smaller than an object
}

// A colour edge is judged as a whole: where a hole cuts most of its rows, the two colours are two
// objects touching, and the rows where they meet flush do not join them; where only a few rows
// are cut, or none, it is one object's print.
TEST(RegionGrowing, AColourEdgeMostlyCutIsTwoObjectsWhereTheyMeetFlush) {
  EXPECT_FALSE(flatJoined({200, 40, 40}, {40, 60, 200}, true, 50, std::nullopt, 6));
  EXPECT_TRUE(flatJoined({200, 40, 40}, {40, 60, 200}, true, 50, std::nullopt, 4));
  EXPECT_TRUE(flatJoined({200, 40, 40}, {40, 60, 200}, true, 50, std::nullopt, 0));
  EXPECT_TRUE(flatJoined({200, 40, 40}, {200, 65, 45}, true, 50, std::nullopt, 6));  // one object's print
}

// The colours are read where the crease test reads the normals, beyond the hole's ends: ends of one
// blended colour between a red and a blue object do not join them.
TEST(RegionGrowing, AHoleIsJudgedByTheColoursBeyondItsEnds) {
  EXPECT_FALSE(flatJoined({200, 40, 40}, {40, 60, 200}, true, 50, Colour{120, 50, 120}));
  EXPECT_TRUE(flatJoined({200, 40, 40}, {200, 40, 40}, true, 50, Colour{120, 50, 120}));
}

TEST(RegionGrowing, ALinkWithoutNormalsIsCutBetweenTwoObjectsColours) {
  EXPECT_TRUE(flatJoined({200, 40, 40}, {200, 40, 40}, false));
  EXPECT_FALSE(flatJoined({200, 40, 40}, {40, 60, 200}, false));
  EXPECT_TRUE(flatJoined({200, 40, 40}, {40, 60, 200}, false, 300));
}

TEST(RegionGrowing, TwoObjectsByChromaticity) {
  pcl::PointXYZRGB a, b;
  a.r = 200, a.g = 40, a.b = 40;
  b.r = 100, b.g = 20, b.b = 20;  // the same colour in shade: one material
  EXPECT_FALSE(pixelsOfTwoObjects(a, b));
  b.r = 200, b.g = 65, b.b = 45;  // 0.10 apart: within what one object's faces and print differ by
  EXPECT_FALSE(pixelsOfTwoObjects(a, b));
  b.r = 40, b.g = 60, b.b = 200;
  EXPECT_TRUE(pixelsOfTwoObjects(a, b));
}

TEST(RegionGrowing, LinksReadBesideTheNormalsAreThoseReadAfterThem) {
  // A box stacked on a box and two beside it: creases cut, and links at every row.
  const auto scene = ccvfh::test::renderScene(320, 240,
                                              {{-0.12f, 0.95f, 0.06f, 0.05f, 0.08f, 0, 200, 30, 30},
                                               {-0.12f, 0.95f, 0.04f, 0.03f, 0.06f, 0.08f, 30, 200, 30},
                                               {0.10f, 0.90f, 0.05f, 0.05f, 0.10f, 0, 30, 30, 200}},
                                              {{0.0f, 0.75f, 0.035f, 0.10f, 200, 200, 30}}, 0.001f);
  const io::Cloud& cloud = *scene.cloud;
  std::vector<char> keep(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) keep[i] = scene.truth[i] > 1;  // the objects' pixels
  LinkOptions lo;
  lo.support_normal = Eigen::Vector3f(0.0f, -0.7071f, -0.7071f);
  std::vector<std::pair<int, int>> creases_after, creases_beside;
  const NormalImage after = computeNormals(cloud, 4, keep, 5);
  const auto parts_after = connectedParts(cloud, keep, after, lo, &creases_after);
  NormalImage beside;
  NormalRows rows;
  auto job = std::async(std::launch::async, [&] { computeNormals(cloud, 4, keep, 5, beside, rows); });
  const auto parts_beside = connectedParts(cloud, keep, beside, lo, &creases_beside, &rows);
  job.get();
  EXPECT_GE(parts_after.size(), 3u);
  EXPECT_FALSE(creases_after.empty());
  EXPECT_EQ(parts_beside, parts_after);
  EXPECT_EQ(creases_beside, creases_after);
}

}  // namespace
}  // namespace ccvfh::segment
