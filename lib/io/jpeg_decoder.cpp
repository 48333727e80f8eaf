#include "io/jpeg_decoder.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include <jpeglib.h>

#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace ccvfh::io {

namespace {

// libjpeg's default error handler calls exit(); ours jumps back with the message instead.
struct JpegErrorState {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {0};
};

void onJpegError(j_common_ptr cinfo) {
  auto* state = reinterpret_cast<JpegErrorState*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, state->message);
  std::longjmp(state->jump, 1);
}
void onJpegMessage(j_common_ptr, int) {}  // corrupt-data warnings: the pixels are still decoded

std::string decodeInto(std::string_view bytes, RasterImage& out) {
  jpeg_decompress_struct cinfo;
  JpegErrorState state;
  cinfo.err = jpeg_std_error(&state.base);
  state.base.error_exit = onJpegError;
  state.base.emit_message = onJpegMessage;
  if (setjmp(state.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return state.message;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.image_width > kMaxImageSide || cinfo.image_height > kMaxImageSide) {
    jpeg_destroy_decompress(&cinfo);
    return "image is larger than 16384 pixels on a side";
  }
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  out.width = cinfo.output_width;
  out.height = cinfo.output_height;
  out.channels = 3;
  out.bit_depth = 8;
  out.bytes.assign(std::size_t{out.width} * out.height * 3, 0);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out.bytes.data() + std::size_t{cinfo.output_scanline} * out.width * 3;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return {};
}

}  // namespace

RasterImage decodeJpeg(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 3 || static_cast<unsigned char>(bytes[0]) != 0xFF || static_cast<unsigned char>(bytes[1]) != 0xD8)
    throw InputError(name, "is not a JPEG image", "expected a .jpg file");
  RasterImage image;
  const std::string error = decodeInto(bytes, image);
  if (!error.empty()) throw InputError(name, "is a damaged JPEG (" + error + ")");
  return image;
}

RasterImage readJpeg(const std::filesystem::path& path) {
  return decodeJpeg(readFileBytes(path, "JPEG image"), path.string());
}

}  // namespace ccvfh::io
