#pragma once
// JPEG colour images through libjpeg-turbo (Debian's libjpeg62-turbo), for RGB-D pairs whose
// colour half is a JPEG (RealSense and Azure Kinect recorders, YCB-Video).
#include <filesystem>
#include <string>
#include <string_view>

#include "io/raster_image.hpp"

namespace ccvfh::io {

// Decodes to 8-bit RGB (grey JPEGs are expanded). Throws InputError (one line) when the bytes
// are not a complete, readable JPEG.
RasterImage decodeJpeg(std::string_view bytes, const std::string& name);
RasterImage readJpeg(const std::filesystem::path& path);

}  // namespace ccvfh::io
