#pragma once
// A decoded raster image as the RGB-D readers and the PNG writers exchange it: row-major,
// interleaved channels, no padding. 8-bit images use `bytes`, 16-bit ones `words` (host order).
#include <cstdint>
#include <vector>

namespace ccvfh::io {

struct RasterImage {
  std::uint32_t width = 0, height = 0;
  int channels = 0;   // 1 (grey or depth) or 3 (RGB)
  int bit_depth = 0;  // 8 or 16 as stored in the file (before any conversion)
  std::vector<std::uint8_t> bytes;   // width * height * channels, when 8-bit
  std::vector<std::uint16_t> words;  // width * height * channels, when 16-bit
};

}  // namespace ccvfh::io
