#include "io/shard.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"

namespace {

using ccvfh::io::InputError;
using ccvfh::io::parseShard;
using ccvfh::io::Shard;
using ccvfh::io::shardRange;

TEST(Shard, ParsesIndexAndCount) {
  const Shard s = parseShard("2/7");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 7u);
  EXPECT_FALSE(s.whole());
  EXPECT_TRUE(parseShard("0/1").whole());
}

TEST(Shard, RefusesWhatIsNotAShardOfN) {
  for (const char* bad : {"3/2", "2/2", "0/0", "1", "/3", "1/", "-1/3", "1/3x", " 1/3", "1/+3", "a/b", "1/2/3"})
    EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(Shard, ErrorNamesTheOption) {
  try {
    parseShard("3/2");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--shard 3/2"), std::string::npos) << e.what();
  }
}

// For every N the slices tile [0, total) in order, and sizes differ by at most one.
TEST(Shard, SlicesTileTheListInOrder) {
  for (std::size_t total : {0u, 1u, 5u, 7u, 100u})
    for (std::size_t n : {1u, 2u, 3u, 7u, 11u}) {
      std::size_t next = 0, smallest = total, largest = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const auto [b, e] = shardRange(total, {i, n});
        EXPECT_EQ(b, next) << total << " " << i << "/" << n;
        EXPECT_LE(b, e);
        next = e;
        smallest = std::min(smallest, e - b);
        largest = std::max(largest, e - b);
      }
      EXPECT_EQ(next, total);
      EXPECT_LE(largest - smallest, 1u);
    }
}

TEST(Shard, WholeListIsOneShard) {
  const auto [b, e] = shardRange(42, Shard{});
  EXPECT_EQ(b, 0u);
  EXPECT_EQ(e, 42u);
}

}  // namespace
