#pragma once
// PNG through libpng (Debian's libpng16). Used for RGB-D frames (8-bit colour, 16-bit depth) and
// for every PNG the tools write (overlays, confusion matrices, plots), so that no tool needs
// OpenCV's imgcodecs, whose Debian build links GDAL and some 140 libraries into every binary.
#include <filesystem>
#include <string>
#include <string_view>

#include "io/raster_image.hpp"

namespace ccvfh::io {

// What a reader should turn the file into.
enum class PngTarget {
  kRgb8,    // colour: palette, grey and alpha are expanded or dropped; 16-bit is reduced to 8
  kDepth16, // depth: must be a single-channel 16-bit PNG; kept exactly
  kMask8    // a mask: one grey channel of any bit depth, into bytes that are 0 where the file's
            // sample is 0 and non-zero elsewhere (a 1-bit mask's 1 reads 255, libpng scales it up;
            // a 16-bit sample reads 0 or 255); colour channels are refused, an alpha is dropped
};

// Decodes the PNG held in `bytes`; `name` is used in error messages. Throws InputError (one line)
// for anything that is not a readable PNG of the wanted kind (an 8-bit depth image, say).
RasterImage decodePng(std::string_view bytes, const std::string& name, PngTarget target);
RasterImage readPng(const std::filesystem::path& path, PngTarget target);

// Encodes RGB (channels 3) or grey (channels 1), 8-bit from `bytes` or, with bit_depth 16, from
// `words` (a depth image, say); grey with bit_depth 1 takes `bytes` of 0 and 1 (a mask, as the
// Washington RGB-D release stores them). The output depends only on the pixels
// (fixed zlib level, no time chunk), so the same image gives the same bytes.
std::string encodePng(const RasterImage& image);

// encodePng, then io::writeFileAtomic.
void writePng(const std::filesystem::path& path, const RasterImage& image);

}  // namespace ccvfh::io
