#pragma once
// A decoded raster image as the RGB-D readers and the PNG writers exchange it: row-major,
// interleaved channels, no padding. 8-bit images use `bytes`, 16-bit ones `words` (host order).
#include <cstdint>
#include <vector>

namespace ccvfh::io {

// Larger than any depth camera; a header that claims more is damaged, and decoding it would try
// to allocate gigabytes.
inline constexpr std::uint32_t kMaxImageSide = 16384;

struct RasterImage {
  std::uint32_t width = 0, height = 0;
  int channels = 0;   // 1 (grey or depth) or 3 (RGB)
  int bit_depth = 0;  // 8 or 16 as stored in the file (before any conversion)
  std::vector<std::uint8_t> bytes;   // width * height * channels, when 8-bit
  std::vector<std::uint16_t> words;  // width * height * channels, when 16-bit
};

}  // namespace ccvfh::io
