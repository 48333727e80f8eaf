#include "io/content_hash.hpp"

#include <gtest/gtest.h>

namespace ccvfh::io {
namespace {

TEST(ContentHash, Fnv1aMatchesPublishedVectors) {
  // Test vectors from the FNV reference (isthe.com/chongo/tech/comp/fnv).
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ull);
  // Hashing in pieces equals hashing at once (fileIdentity reads in blocks).
  EXPECT_EQ(fnv1a64("bar", 3, fnv1a64("foo", 3)), fnv1a64("foobar", 6));
}

TEST(ContentHash, HexIsSixteenLowerCaseDigits) {
  EXPECT_EQ(hex64(0), "0000000000000000");
  EXPECT_EQ(hex64(0x85944171f73967e8ull), "85944171f73967e8");
}

}  // namespace
}  // namespace ccvfh::io
