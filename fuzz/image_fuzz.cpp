// Fuzzes the image readers behind RGB-D pairs (our libpng / libjpeg-turbo error handling: a
// longjmp back from either library must end in a clean InputError). The first byte picks the
// reader: colour PNG, 16-bit depth PNG, JPEG or a mask PNG (any grey bit depth, as the
// Washington images' 1-bit masks).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/input_error.hpp"
#include "io/jpeg_decoder.hpp"
#include "io/png_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    ccvfh::io::RasterImage img;
    switch (data[0] % 4) {
      case 0: img = ccvfh::io::decodePng(bytes, "fuzz.png", ccvfh::io::PngTarget::kRgb8); break;
      case 1: img = ccvfh::io::decodePng(bytes, "fuzz_depth.png", ccvfh::io::PngTarget::kDepth16); break;
      case 2: img = ccvfh::io::decodeJpeg(bytes, "fuzz.jpg"); break;
      default: img = ccvfh::io::decodePng(bytes, "fuzz_mask.png", ccvfh::io::PngTarget::kMask8); break;
    }
    volatile unsigned sink = 0;  // touch every pixel: a wrong size is an ASan report
    for (auto b : img.bytes) sink = sink + b;
    for (auto w : img.words) sink = sink + w;
  } catch (const ccvfh::io::InputError&) {
  }
  return 0;
}
