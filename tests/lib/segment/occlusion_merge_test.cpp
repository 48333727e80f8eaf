#include "segment/occlusion_merge.hpp"

#include <cstdint>

#include <gtest/gtest.h>

#include "hand_made_frame.hpp"

namespace occlusion_merge_test {

// A wall facing the camera 1 m away, 60 pixels wide and 20 high, with a nearer strip (0.8 m) over
// columns 20-39: parts 0 (columns 0-19) and 1 (columns 40-59) are what the strip leaves of it,
// coplanar, so every row votes for joining them. The strip is in no part.
using CutWall = ccvfh::segment::testing::HandMadeFrame;

CutWall cutWall(std::uint8_t lr, std::uint8_t lg, std::uint8_t lb, std::uint8_t rr, std::uint8_t rg, std::uint8_t rb) {
  constexpr int kCols = 60, kRows = 20;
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

}  // namespace occlusion_merge_test
