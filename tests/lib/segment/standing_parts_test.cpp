#include "segment/standing_parts.hpp"

#include <cstdint>

#include <gtest/gtest.h>

namespace standing_parts_test {
using ccvfh::io::Cloud;

// Two parts side by side on a 40x20 grid, each a wall rising from the table (height 0 at the
// bottom row) to 9.5 cm: they touch along 20 pixels and end at the same height, which is what
// the inside and the outside of a bowl look like to the rim rule. Columns 0-19 are part 0 in
// `left`, 20-39 part 1 in `right`.
struct TwoWalls {
  Cloud cloud;
  std::vector<std::vector<int>> parts{2};
};

TwoWalls twoWalls(std::uint8_t lr, std::uint8_t lg, std::uint8_t lb, std::uint8_t rr, std::uint8_t rg, std::uint8_t rb) {
  TwoWalls s;
  s.cloud.width = 40;
  s.cloud.height = 20;
  s.cloud.resize(40 * 20);
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 40; ++u) {
      auto& p = s.cloud[v * 40 + u];
      p.x = 0.005f * u;
      p.y = -0.005f * (19 - v);  // optical frame: y down, so height above the table is -y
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
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, kSupport, 0.032f);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].size(), 800u);
}

TEST(StandingParts, EquallyTallObjectsOfTwoColoursStayApart) {
  // A white mug in front of a red cap, the same height: Washington table_1, most frames.
  const TwoWalls s = twoWalls(230, 225, 220, 200, 30, 30);
  const auto joined = ccvfh::segment::rejoinStandingParts(s.cloud, s.parts, {}, kSupport, 0.032f);
  EXPECT_EQ(joined.size(), 2u);
}

}  // namespace standing_parts_test
