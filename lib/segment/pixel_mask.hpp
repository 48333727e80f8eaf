#pragma once
// Walking a pixel mask (one char per pixel, non-zero where set) to its set pixels. After the
// table is removed, about nine in ten pixels of a tabletop frame are unset (mOSD learn: 27 k of
// 307 k kept, median); the walks over a mask skip its zero runs a word at a time instead of
// testing them a byte and a branch at a time.
#include <cstdint>
#include <cstring>

namespace ccvfh::segment {

// The first i in [from, end) with mask[i] != 0, or end. Zero runs go eight bytes at a time.
inline int nextSet(const char* mask, int from, int end) {
  int i = from;
  for (; i + 8 <= end; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, mask + i, sizeof word);
    if (word) break;
  }
  while (i < end && !mask[i]) ++i;
  return i;
}

}  // namespace ccvfh::segment
