#include "io/png_codec.hpp"

#include <algorithm>
#include <csetjmp>
#include <cstring>
#include <limits>

#include <png.h>

#include "io/atomic_file.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace ccvfh::io {

namespace {

// libpng reports errors by longjmp; the message is kept here so that the C++ side can throw it
// after the jump (throwing through libpng's C frames is not safe).
struct PngErrorState {
  std::jmp_buf jump;
  char message[256] = {0};
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::strncpy(state->message, msg ? msg : "unknown libpng error", sizeof(state->message) - 1);
  std::longjmp(state->jump, 1);
}
void onPngWarning(png_structp, png_const_charp) {}  // a warning never changes the pixels we read

struct MemoryReader {
  std::string_view bytes;
  std::size_t offset = 0;
};
void readFromMemory(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (n > r->bytes.size() - r->offset) png_error(png, "file ends inside the image data (truncated)");
  std::memcpy(out, r->bytes.data() + r->offset, n);
  r->offset += n;
}

void appendToString(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void flushNothing(png_structp) {}

// PNG stores 16-bit samples big-endian; RasterImage::words are in host order.
bool hostIsLittleEndian() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// Returns an empty string on success, else libpng's or our own message. Kept free of objects with
// destructors between setjmp and the jumps, as longjmp requires.
std::string decodeInto(std::string_view bytes, PngTarget target, RasterImage& out) {
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  MemoryReader reader{bytes, 0};
  std::vector<png_bytep> rows;
  if (setjmp(state.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return state.message;
  }
  png_set_read_fn(png, &reader, readFromMemory);
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
  out.width = width;
  out.height = height;
  out.bit_depth = depth;
  if (target == PngTarget::kDepth16) {
    if (type != PNG_COLOR_TYPE_GRAY || depth != 16) {
      png_destroy_read_struct(&png, &info, nullptr);
      return depth != 16 ? "is an " + std::to_string(depth) + "-bit image, not a 16-bit depth image"
                         : "has colour channels, not a single-channel 16-bit depth image";
    }
    out.channels = 1;
    if (hostIsLittleEndian()) png_set_swap(png);
    out.words.assign(std::size_t{width} * height, 0);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y)
      rows[y] = reinterpret_cast<png_bytep>(out.words.data() + std::size_t{y} * width);
  } else if (target == PngTarget::kMask8) {
    if (type != PNG_COLOR_TYPE_GRAY && type != PNG_COLOR_TYPE_GRAY_ALPHA) {
      png_destroy_read_struct(&png, &info, nullptr);
      return "has colour channels, not a single-channel mask";
    }
    if (depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    png_set_strip_alpha(png);
    png_read_update_info(png, info);
    out.channels = 1;
    // 16-bit samples are read whole and made bytes by decodePng: libpng's reduction to 8 bits
    // keeps the high byte, and would read a 16-bit mask of 0 and 1 as empty.
    rows.resize(height);
    if (depth == 16) {
      out.words.assign(std::size_t{width} * height, 0);
      for (png_uint_32 y = 0; y < height; ++y)
        rows[y] = reinterpret_cast<png_bytep>(out.words.data() + std::size_t{y} * width);
    } else {
      out.bytes.assign(std::size_t{width} * height, 0);
      for (png_uint_32 y = 0; y < height; ++y) rows[y] = out.bytes.data() + std::size_t{y} * width;
    }
  } else {
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (depth == 16) png_set_strip_16(png);
    png_set_strip_alpha(png);  // an alpha channel, or a tRNS chunk that palette_to_rgb expanded
    png_read_update_info(png, info);
    if (png_get_channels(png, info) != 3 || png_get_bit_depth(png, info) != 8) {
      png_destroy_read_struct(&png, &info, nullptr);
      return "has a pixel layout that cannot be read as 8-bit RGB";
    }
    out.channels = 3;
    out.bytes.assign(std::size_t{width} * height * 3, 0);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = out.bytes.data() + std::size_t{y} * width * 3;
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return {};
}

std::string encodeInto(const RasterImage& image, std::string& out) {
  PngErrorState state;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  std::vector<png_bytep> rows(image.height);
  if (setjmp(state.jump)) {
    png_destroy_write_struct(&png, &info);
    return state.message;
  }
  png_set_write_fn(png, &out, appendToString, flushNothing);
  png_set_compression_level(png, 6);
  const bool wide = image.bit_depth == 16, packed = image.bit_depth == 1;
  png_set_IHDR(png, info, image.width, image.height, wide ? 16 : packed ? 1 : 8,
               image.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (wide && hostIsLittleEndian()) png_set_swap(png);
  if (packed) png_set_packing(png);  // one 0/1 byte per pixel in, eight pixels a byte in the file
  const std::size_t stride = std::size_t{image.width} * image.channels;
  for (std::uint32_t y = 0; y < image.height; ++y)  // libpng's API is not const
    rows[y] = wide ? reinterpret_cast<png_bytep>(const_cast<std::uint16_t*>(image.words.data() + y * stride))
                   : const_cast<png_bytep>(image.bytes.data() + y * stride);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace

RasterImage decodePng(std::string_view bytes, const std::string& name, PngTarget target) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw InputError(name, "is not a PNG image", "expected a .png file");
  RasterImage image;
  const std::string error = decodeInto(bytes, target, image);
  if (!error.empty()) {
    const bool ours = error.rfind("is ", 0) == 0 || error.rfind("has ", 0) == 0;
    throw InputError(name, ours ? error : "is a damaged PNG (" + error + ")",
                     target == PngTarget::kDepth16 ? "give the 16-bit depth PNG of the frame" : "");
  }
  if (target == PngTarget::kMask8 && !image.words.empty()) {
    image.bytes.resize(image.words.size());
    std::transform(image.words.begin(), image.words.end(), image.bytes.begin(),
                   [](std::uint16_t w) { return static_cast<std::uint8_t>(w != 0 ? 255 : 0); });
    image.words.clear();
  }
  return image;
}

RasterImage readPng(const std::filesystem::path& path, PngTarget target) {
  return decodePng(readFileBytes(path, "PNG image"), path.string(), target);
}

std::string encodePng(const RasterImage& image) {
  const std::size_t samples = std::size_t{image.width} * image.height * image.channels;
  const bool sized = image.bit_depth == 16 ? image.words.size() == samples : image.bytes.size() == samples;
  if ((image.channels != 1 && image.channels != 3) || image.width == 0 || image.height == 0 || !sized)
    throw InputError("encodePng: the image is empty or its size does not match its pixels (a bug)");
  if (image.bit_depth == 1 && (image.channels != 1 || std::any_of(image.bytes.begin(), image.bytes.end(), [](std::uint8_t b) { return b > 1; })))
    throw InputError("encodePng: a 1-bit image is one grey channel of 0 and 1 (a bug)");
  std::string out;
  const std::string error = encodeInto(image, out);
  if (!error.empty()) throw InputError("PNG encoding failed: " + error);
  return out;
}

void writePng(const std::filesystem::path& path, const RasterImage& image) { writeFileAtomic(path, encodePng(image)); }

}  // namespace ccvfh::io
