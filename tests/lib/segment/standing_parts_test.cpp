#include "segment/standing_parts.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "hand_made_frame.hpp"

namespace standing_parts_test {
using ccvfh::io::Cloud;

// Two parts side by side on a 40x20 grid, each a wall rising from `base` above the table (at the
// bottom row) to 9.5 cm higher: they touch along 20 pixels and end at the same height, which is
// what the inside and the outside of a bowl look like to the rim rule. Columns 0-19 are part 0 in
// `left`, 20-39 part 1 in `right`.
struct TwoWalls {
  Cloud cloud;
  std::vector<std::vector<int>> parts{2};
};

TwoWalls twoWalls(std::uint8_t lr, std::uint8_t lg, std::uint8_t lb, std::uint8_t rr, std::uint8_t rg, std::uint8_t rb,
                  float base = 0) {
  TwoWalls s;
  s.cloud.width = 40;
  s.cloud.height = 20;
  s.cloud.resize(40 * 20);
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 40; ++u) {
      auto& p = s.cloud[v * 40 + u];
      p.x = 0.005f * u;
      p.y = -base - 0.005f * (19 - v);  // optical frame: y down, so height above the table is -y
      p.z = 1.0f;
      const bool left = u < 20;
      p.r = left ? lr : rr;
      p.g = left ? lg : rg;
      p.b = left ? lb : rb;
      s.parts[left ? 0 : 1].push_back(v * 40 + u);
    }
  return s;
}

const Eigen::Vector4f kSupport(0, -1, 0, 0);  // height = -y

TEST(StandingParts, SameRimOfOneMaterialIsOneObject) {
  const TwoWalls s = twoWalls(200, 60, 40, 150, 45, 30);  // one red-orange, the shaded side darker
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), 800u);
}

TEST(StandingParts, SameRimOfOneMaterialCarriedByAnotherObjectIsOneObject) {
  // A bowl on a box, 10 cm up: neither part stands on the table, both rest on one level (mOSD test57).
  const TwoWalls s = twoWalls(200, 60, 40, 150, 45, 30, 0.10f);
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), 800u);
}

TEST(StandingParts, EquallyTallObjectsOfTwoColoursStayApart) {
  // A white mug in front of a red cap, the same height: Washington table_1, most frames.
  const TwoWalls s = twoWalls(230, 225, 220, 200, 30, 30);
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f);
  EXPECT_EQ(joined.size(), 2u);
}

// A flared bowl seen from above and in front, on a 20x30 grid: rows 0-14 are the rim and the
// inside (part 0: the inside bottom 1.5 cm up in rows 0-4, 5 cm behind the rim; the rim 9 cm up in
// rows 5-14, 1 m away), rows 15-29 the outer wall under the rim (part 1: 6 cm down to 1 cm up),
// `wall_depth` away, deeper than the rim by more than a link's reach. Both stand, both are one
// green, and their tops differ by 3 cm, so the same-rim rule does not join them.
ccvfh::segment::testing::HandMadeFrame flaredBowl(float wall_depth) {
  constexpr int kCols = 20, kRows = 30;
  auto s = ccvfh::segment::testing::handMadeFrame(kCols, kRows, 2);
  for (int v = 0; v < kRows; ++v)
    for (int u = 0; u < kCols; ++u) {
      auto& p = s.cloud[v * kCols + u];
      float height = 0;
      if (v < 5) { height = 0.015f; p.z = 1.05f; }
      else if (v < 15) { height = 0.09f; p.z = 1.0f + 0.001f * static_cast<float>(v - 5); }
      else { height = 0.06f - 0.05f * static_cast<float>(v - 15) / 14.0f; p.z = wall_depth; }
      p.x = 0.005f * static_cast<float>(u) * (v < 15 ? 1.0f : 0.8f) + (v < 15 ? 0.0f : 0.01f);
      p.y = -height;
      p.r = 170; p.g = 220; p.b = 190;
      s.parts[v < 15 ? 0 : 1].push_back(v * kCols + u);
    }
  return s;
}

TEST(StandingParts, AFlaredRimAndTheWallItHidesAreOneObject) {
  // Washington table_1's bowl, frames 38-62: the wall under the rim lies within the rim's outline.
  const auto s = flaredBowl(1.03f);
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), 600u);
}

TEST(StandingParts, APartSeenUnderAnotherButBeyondItsOutlineStaysApart) {
  // The same contact in the image, but the lower part stands 10 cm behind the upper one's outline:
  // an object seen below another that leans over it, not a wall hidden by its own rim.
  const auto s = flaredBowl(1.15f);
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f);
  EXPECT_EQ(joined.size(), 2u);
}

// A bowl seen from straight above (the camera 1 m over the table) on a 41x41 grid: its wall, every
// pixel 7-17 pixels from (20, 20), from 2 cm up at its foot to the rim 7 cm up, one green; its
// floor, 1.2 cm up, the pixels within 4.5 of (20, 18) less the wall's, `floor_rgb`. Part 0 is the
// wall (with `split_wall` only its half behind the floor, rows up to 20, and part 2 the half in
// front: they meet along 22 pixels), part 1 the floor. All stand, and the floor ends 6 cm lower.
// `whole_wall` false keeps only the wall behind the floor: a wall or a blind behind a lower
// object, which it does not surround.
const Eigen::Vector4f kTableBelow(0, 0, -1, 1);  // height = 1 - z
struct BowlFromAbove {
  bool whole_wall = true, split_wall = false;
  std::array<std::uint8_t, 3> floor_rgb{170, 220, 190};
};
ccvfh::segment::testing::HandMadeFrame bowlFromAbove(const BowlFromAbove& b) {
  constexpr int kSide = 41, kC = 20;
  auto s = ccvfh::segment::testing::handMadeFrame(kSide, kSide, b.split_wall ? 3 : 2);
  for (int v = 0; v < kSide; ++v)
    for (int u = 0; u < kSide; ++u) {
      const float r = std::hypot(static_cast<float>(u - kC), static_cast<float>(v - kC));
      const bool wall = r >= 7 && r <= 17 && (b.whole_wall || v <= kC);
      const bool floor = !wall && std::hypot(static_cast<float>(u - kC), static_cast<float>(v - kC + 2)) <= 4.5f;
      auto& p = s.cloud[v * kSide + u];
      if (!wall && !floor) {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const float height = wall ? 0.07f - 0.05f * (r - 7) / 10 : 0.012f;
      p.x = 0.005f * static_cast<float>(u - kC);
      p.y = 0.005f * static_cast<float>(v - kC);
      p.z = 1.0f - height;
      const std::array<std::uint8_t, 3> c = wall ? std::array<std::uint8_t, 3>{170, 220, 190} : b.floor_rgb;
      p.r = c[0]; p.g = c[1]; p.b = c[2];
      s.parts[floor ? 1 : b.split_wall && v > kC ? 2 : 0].push_back(v * kSide + u);
    }
  return s;
}

std::size_t pointsOf(const std::vector<std::vector<int>>& parts) {
  std::size_t n = 0;
  for (const auto& p : parts) n += p.size();
  return n;
}

TEST(StandingParts, AnOpenContainersFloorSurroundedByItsWallIsPartOfItOfAnyColour) {
  // The floor lit from above: a glossy bowl's highlight whitens it (chromaticity 0.1 from the wall's).
  for (const auto floor_rgb : {std::array<std::uint8_t, 3>{170, 220, 190}, std::array<std::uint8_t, 3>{240, 236, 238}}) {
    const auto s = bowlFromAbove({true, false, floor_rgb});
    const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kTableBelow, 0.032f);
    ASSERT_EQ(joined.size(), 1u);
    EXPECT_EQ(joined[0].size(), pointsOf(s.parts));
  }
}

TEST(StandingParts, AFloorIsJoinedToAWallThatCameInTwoParts) {
  // The wall before the floor and the wall behind it, joined by the same-rim rule first.
  const auto s = bowlFromAbove({true, true});
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kTableBelow, 0.032f);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), pointsOf(s.parts));
}

TEST(StandingParts, ALowerPartUnderAnothersOutlineThatDoesNotSurroundItStaysApart) {
  // Washington table_1: the cereal box under the outline of the window's blinds and sill behind it.
  const auto s = bowlFromAbove({false});
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kTableBelow, 0.032f);
  EXPECT_EQ(joined.size(), 2u);
}

// A flat frame facing the camera, 1 m away, columns 5 mm apart, every normal towards the camera
// (so nothing faces up): pixel (u, v) lies height(u, v) above the table, has colour(u, v) and
// belongs to part(u, v).
template <typename Height, typename Colour, typename Part>
ccvfh::segment::testing::HandMadeFrame facingTheCamera(int cols, int rows, std::size_t parts, Height height,
                                                       Colour colour, Part part) {
  auto s = ccvfh::segment::testing::handMadeFrame(cols, rows, parts);
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < cols; ++u) {
      auto& p = s.cloud[v * cols + u];
      p.x = 0.005f * static_cast<float>(u);
      p.y = -height(u, v);
      p.z = 1.0f;
      const std::array<std::uint8_t, 3> c = colour(u, v);
      p.r = c[0]; p.g = c[1]; p.b = c[2];
      s.normals.normal.emplace_back(0.0f, 0.0f, -1.0f);
      s.normals.valid_.push_back(1);
      s.parts[part(u, v)].push_back(v * cols + u);
    }
  return s;
}

// A bottle seen from the front on a 20x30 grid: rows 0-7 its cap, blue (part 0, 20-24 cm up: it
// does not stand), rows 8-29 its body, white (part 1, 0-19 cm up).
ccvfh::segment::testing::HandMadeFrame cappedBottle() {
  return facingTheCamera(
      20, 30, 2,
      [](int, int v) { return v < 8 ? 0.24f - 0.005f * static_cast<float>(v) : 0.19f * static_cast<float>(29 - v) / 21.0f; },
      [](int, int v) { return v < 8 ? std::array<std::uint8_t, 3>{40, 60, 200} : std::array<std::uint8_t, 3>{230, 230, 225}; },
      [](int, int v) { return v < 8 ? 0 : 1; });
}

TEST(StandingParts, APartOfAnotherColourHeldUpByNothingElseIsJoinedWhenOnlyItsColourEdgeSetItApart) {
  const auto s = cappedBottle();
  // Step 4 set the cap apart at its colour edge (a pixel pair across it, rows 7 and 8).
  const std::vector<std::pair<int, int>> edge{{7 * 20 + 10, 8 * 20 + 10}};
  EXPECT_EQ(ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, edge, {}, kSupport, 0.032f, &s.normals).size(), 1u);
  // Set apart otherwise (a depth jump, a crease): two materials are two objects.
  EXPECT_EQ(ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f, &s.normals).size(), 2u);
}

// Two slats of one blind hanging side by side on a 40x10 grid, 20-25 cm above the table (neither
// stands), white: columns 0-19 are part 0, 20-39 part 1.
ccvfh::segment::testing::HandMadeFrame twoSlats() {
  return facingTheCamera(
      40, 10, 2, [](int, int v) { return 0.25f - 0.005f * static_cast<float>(v); },
      [](int, int) { return std::array<std::uint8_t, 3>{230, 230, 225}; }, [](int u, int) { return u < 20 ? 0 : 1; });
}

TEST(StandingParts, PartsThatOnlyTheirShapeSetApartAreOneWhenNeitherStandsNorHoldsTheOtherUp) {
  const auto s = twoSlats();
  // Step 4 cut them apart by shape alone (a pixel pair across the cut, columns 19 and 20).
  const std::vector<std::pair<int, int>> edge{{5 * 40 + 19, 5 * 40 + 20}};
  EXPECT_EQ(ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, edge, kSupport, 0.032f, &s.normals).size(), 1u);
  // Set apart otherwise, two parts of one colour that do not stand stay apart.
  EXPECT_EQ(ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f, &s.normals).size(), 2u);
}

// On a 30x30 grid, one colour: part 0 (rows 0-9, columns 0-19) hangs 20-24.5 cm up, over part 1
// (rows 10-29, columns 0-19; 19 cm down to the table), and beside part 2 (rows 0-29, columns
// 20-29; 25 cm down to the table). Parts 1 and 2 stand and their tops differ by 6 cm: two objects.
// Part 0 touches part 1 along 20 pixels and part 2 along 10.
ccvfh::segment::testing::HandMadeFrame aPieceBetweenTwoObjects() {
  auto part = [](int u, int v) { return u >= 20 ? 2 : v < 10 ? 0 : 1; };
  return facingTheCamera(
      30, 30, 3,
      [part](int u, int v) {
        const float from_bottom = static_cast<float>(29 - v);
        return part(u, v) == 2 ? 0.25f * from_bottom / 29.0f
               : part(u, v) == 0 ? 0.245f - 0.005f * static_cast<float>(v)
                                 : 0.19f * from_bottom / 19.0f;
      },
      [](int, int) { return std::array<std::uint8_t, 3>{200, 60, 40}; }, part);
}

TEST(StandingParts, AHangingPartIsJoinedOnlyToThePartItTouchesMost) {
  const auto s = aPieceBetweenTwoObjects();
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, {}, kSupport, 0.032f, &s.normals);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(joined[0].size() + joined[1].size(), 900u);
  // Parts 0 and 1 are one (20 x 30 pixels), part 2 stays alone (10 x 30).
  EXPECT_TRUE((joined[0].size() == 600u && joined[1].size() == 300u) ||
              (joined[0].size() == 300u && joined[1].size() == 600u));
}

// One part seen from the front on a 30-column grid, rows from the top: `wall_rows` of a wall facing
// the camera rising from `wall_base` to `wall_top`, then `patch_rows` of an up-facing surface at
// `patch_height`, then `front_rows` of the carrier's front face from 8 mm (the removed table band)
// up to the patch. The normals are given, not estimated: splitStacks only reads heights and
// which pixels face up.
using Carried = ccvfh::segment::testing::HandMadeFrame;

Carried carried(float patch_height, float wall_base, float wall_top, int patch_rows = 10) {
  constexpr int kCols = 30, kWallRows = 40, kFrontRows = 6;
  const int rows = kWallRows + patch_rows + kFrontRows;
  Carried s = ccvfh::segment::testing::handMadeFrame(kCols, rows, 1);
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < kCols; ++u) {
      float height = patch_height;
      Eigen::Vector3f normal(0, -1, 0);  // up: the support normal below
      if (v < kWallRows) {
        height = wall_top - (wall_top - wall_base) * static_cast<float>(v) / (kWallRows - 1);
        normal = Eigen::Vector3f(0, 0, -1);
      } else if (v >= kWallRows + patch_rows) {
        const float t = static_cast<float>(v - kWallRows - patch_rows) / (kFrontRows - 1);
        height = patch_height - (patch_height - 0.008f) * t;
        normal = Eigen::Vector3f(0, 0, -1);
      }
      auto& p = s.cloud[v * kCols + u];
      p.x = 0.005f * u;
      p.y = -height;
      p.z = 1.0f;
      s.normals.normal.push_back(normal);
      s.normals.valid_.push_back(1);
      s.parts[0].push_back(v * kCols + u);
    }
  return s;
}

TEST(StandingParts, ABoxOnABookTwoCentimetresThickIsCutFromIt) {
  // mOSD test59: a DVD box standing on a book lying flat, faces flush, both blue.
  const Carried s = carried(0.02f, 0.02f, 0.16f);
  const auto split = ccvfh::segment::splitStacks(s.cloud, s.normals, s.parts, kSupport, 100);
  ASSERT_EQ(split.size(), 2u);
  EXPECT_EQ(split[0].size() + split[1].size(), s.cloud.size());
  // The book (its top and its front, the last 16 rows) is one piece; the box is the other, less
  // the wall's lowest pixels that lie within the patch's noise (the cut is a bin edge above it).
  const std::size_t box = split[0].front() < split[1].front() ? 0 : 1;
  const int first_book_pixel = 40 * 30;
  for (int i : split[box]) EXPECT_LT(i, first_book_pixel);
  EXPECT_GE(split[box].size(), 36u * 30u);
}

TEST(StandingParts, AnUpFacingPatchHalfACentimetreAboveThePartsBottomIsNoCarrier) {
  // The inside bottom of a bowl on its foot ring: 5 mm above the bowl's lowest points, with the
  // walls rising above it. Cutting there would take the foot off the bowl.
  const Carried s = carried(0.013f, 0.013f, 0.08f);
  const auto split = ccvfh::segment::splitStacks(s.cloud, s.normals, s.parts, kSupport, 100);
  EXPECT_EQ(split.size(), 1u);
}

TEST(StandingParts, ALedgeBesideAWallThatReachesTheTableIsNoCarrier) {
  // Washington table_1's caps: the brim, 3 cm up, beside the crown's wall, which goes down to the
  // table. Up to the brim's height the part is mostly that wall (a fifth of its pixels face up),
  // so the brim carries nothing and the cap stays whole.
  const Carried s = carried(0.03f, 0.008f, 0.11f, 4);
  const auto split = ccvfh::segment::splitStacks(s.cloud, s.normals, s.parts, kSupport, 100);
  EXPECT_EQ(split.size(), 1u);
  // The same ledge with a wall that stands on it (a box on a thin book, the book's top mostly
  // hidden by the box) is still a carrier: what is under the ledge's height is the ledge and its
  // front face.
  const Carried book = carried(0.03f, 0.03f, 0.11f, 4);
  EXPECT_EQ(ccvfh::segment::splitStacks(book.cloud, book.normals, book.parts, kSupport, 100).size(), 2u);
}

}  // namespace standing_parts_test
