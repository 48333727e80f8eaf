#pragma once
// The images the tools draw are OpenCV matrices (BGR, as cv::putText and friends expect); the
// PNG writer (png_codec.hpp) takes RGB rasters. Header-only, so that lib/io itself needs no OpenCV.
#include <opencv2/core.hpp>

#include "io/raster_image.hpp"

namespace ccvfh::io {

// An 8-bit BGR (CV_8UC3) or grey (CV_8UC1) matrix as an RGB or grey raster.
inline RasterImage rasterFromBgr(const cv::Mat& image) {
  RasterImage r;
  r.width = static_cast<std::uint32_t>(image.cols);
  r.height = static_cast<std::uint32_t>(image.rows);
  r.channels = image.channels() == 1 ? 1 : 3;
  r.bit_depth = 8;
  r.bytes.resize(static_cast<std::size_t>(image.cols) * image.rows * r.channels);
  std::size_t k = 0;
  for (int y = 0; y < image.rows; ++y) {
    const unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = 0; x < image.cols; ++x) {
      if (r.channels == 1) {
        r.bytes[k++] = row[x];
      } else {
        r.bytes[k++] = row[3 * x + 2];
        r.bytes[k++] = row[3 * x + 1];
        r.bytes[k++] = row[3 * x];
      }
    }
  }
  return r;
}

}  // namespace ccvfh::io
