#include "segment/pixel_mask.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace pixel_mask_test {
using ccvfh::segment::nextSet;

TEST(PixelMask, NextSetFindsEverySetPixelWhereverItLiesInAWord) {
  for (int at = 0; at < 40; ++at) {
    std::vector<char> mask(40, 0);
    mask[at] = 1;
    EXPECT_EQ(nextSet(mask.data(), 0, 40), at);
    EXPECT_EQ(nextSet(mask.data(), at, 40), at);
    EXPECT_EQ(nextSet(mask.data(), at + 1, 40), 40);  // none after it: the end
    EXPECT_EQ(nextSet(mask.data(), 0, at), at);       // none before the end given
  }
  std::vector<char> mask(19, 0);
  mask[3] = 7;  // any non-zero byte is set
  mask[17] = 1;
  EXPECT_EQ(nextSet(mask.data(), 0, 19), 3);
  EXPECT_EQ(nextSet(mask.data(), 4, 19), 17);
  EXPECT_EQ(nextSet(mask.data(), 19, 19), 19);
}

}  // namespace pixel_mask_test
