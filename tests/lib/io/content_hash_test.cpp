#include "io/content_hash.hpp"

#include <string>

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

TEST(ContentHash, Xxh3MatchesThePublishedVectorAndSeesOneChangedByte) {
  // XXH3_64bits of the empty input, seed 0 (xxHash's README and its sanity checks).
  EXPECT_EQ(xxh3_64("", 0), 0x2d06800538d394c2ull);
  // Inputs of each of XXH3's length classes (up to 16, 128, 240 bytes, and longer) tell one bit apart.
  for (std::size_t n : {std::size_t{3}, std::size_t{100}, std::size_t{200}, std::size_t{5000}}) {
    std::string a(n, 'x'), b = a;
    b[n / 2] ^= 1;
    EXPECT_NE(xxh3_64(a.data(), n), xxh3_64(b.data(), n)) << n;
  }
}

TEST(ContentHash, HexIsSixteenLowerCaseDigits) {
  EXPECT_EQ(hex64(0), "0000000000000000");
  EXPECT_EQ(hex64(0x85944171f73967e8ull), "85944171f73967e8");
}

}  // namespace
}  // namespace ccvfh::io
