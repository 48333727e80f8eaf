#include "segment/occlusion_merge.hpp"

#include <cstdint>

#include <gtest/gtest.h>

#include "hand_made_frame.hpp"

namespace occlusion_merge_test {

// A wall facing the camera 1 m away, 60 pixels wide and 20 (or `rows`) high, with a nearer strip (0.8 m) over
// columns 20-39: parts 0 (columns 0-19) and 1 (columns 40-59) are what the strip leaves of it,
// coplanar, so every row votes for joining them. The strip is in no part.
using CutWall = ccvfh::segment::testing::HandMadeFrame;

CutWall cutWall(std::uint8_t lr, std::uint8_t lg, std::uint8_t lb, std::uint8_t rr, std::uint8_t rg, std::uint8_t rb,
                int kRows = 20) {
  constexpr int kCols = 60;
  CutWall s = ccvfh::segment::testing::handMadeFrame(kCols, kRows, 2);
  for (int v = 0; v < kRows; ++v)
    for (int u = 0; u < kCols; ++u) {
      const bool strip = u >= 20 && u < 40, left = u < 20;
      auto& p = s.cloud[v * kCols + u];
      p.z = strip ? 0.8f : 1.0f;
      p.x = 0.002f * (u - 30) * p.z;
      p.y = 0.002f * (v - 10) * p.z;
      p.r = left ? lr : rr;
      p.g = left ? lg : rg;
      p.b = left ? lb : rb;
      s.normals.normal.emplace_back(0, 0, -1);
      s.normals.valid_.push_back(1);
      if (!strip) s.parts[left ? 0 : 1].push_back(v * kCols + u);
    }
  return s;
}

TEST(OcclusionMerge, TheTwoEndsOfOnePrintedBoxAreJoined) {
  // One box whose two visible ends show different parts of its print: 0.098 apart in mean
  // chromaticity, less than the 0.105 of mOSD learn31.
  const CutWall s = cutWall(200, 80, 60, 180, 100, 80);
  const auto merged = ccvfh::segment::mergeOccludedParts(s.cloud, s.normals, s.parts, {});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(merged[0].size(), 800u);
}

TEST(OcclusionMerge, TwoBoxesOfOtherColoursBehindOneObjectStayApart) {
  // mOSD test57: a yellow box and a red one side by side behind a nearer box, faces coplanar.
  const CutWall s = cutWall(220, 200, 40, 200, 40, 40);
  const auto merged = ccvfh::segment::mergeOccludedParts(s.cloud, s.normals, s.parts, {});
  EXPECT_EQ(merged.size(), 2u);
}

TEST(OcclusionMerge, EndsAlignedOnAFewOfTheirSharedRowsOnlyStayApart) {
  // Washington table_1, frames 46-60: the cereal box and the robot arm's wires beside it, a cap in
  // front of the gap, both of a grey mean colour. The wires face every way; the chord across the
  // cap lies in both surfaces on 6 of the 60 rows they share, more than the minimum of votes but
  // a tenth of the rows, as chance gives it.
  CutWall s = cutWall(120, 110, 100, 120, 110, 100, 60);
  for (int i : s.parts[1])
    if (i / 60 >= 6) s.normals.normal[static_cast<std::size_t>(i)] = Eigen::Vector3f(0.7071f, 0, -0.7071f);
  EXPECT_EQ(ccvfh::segment::mergeOccludedParts(s.cloud, s.normals, s.parts, {}).size(), 2u);
  // Aligned on 12 of the 60 rows, a fifth, they are taken for one surface.
  for (int i : s.parts[1])
    if (i / 60 < 12) s.normals.normal[static_cast<std::size_t>(i)] = Eigen::Vector3f(0, 0, -1);
  EXPECT_EQ(ccvfh::segment::mergeOccludedParts(s.cloud, s.normals, s.parts, {}).size(), 1u);
}

}  // namespace occlusion_merge_test
