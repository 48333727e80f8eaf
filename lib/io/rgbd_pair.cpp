#include "io/rgbd_pair.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <future>
#include <limits>
#include <string>

#include "io/input_error.hpp"
#include "io/jpeg_decoder.hpp"
#include "io/png_codec.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool isColourImagePath(const fs::path& path) {
  const std::string e = lowerExtension(path);
  return e == ".png" || e == ".jpg" || e == ".jpeg";
}

fs::path depthImagePathFor(const fs::path& colour) {
  return colour.parent_path() / (colour.stem().string() + "_depth.png");
}

namespace {

// The depth image of the pair `colour` is the colour half of: `depth_given`, or else the one the
// Washington rule names. Throws for a depth image given as the colour one, or one that is missing.
fs::path pairedDepthPath(const fs::path& colour, const fs::path& depth_given) {
  if (depth_given.empty() && endsWith(colour.stem().string(), "_depth"))
    throw InputError(colour, "is the depth half of an RGB-D pair", "pass the colour image; its depth is found beside it");
  const fs::path depth = depth_given.empty() ? depthImagePathFor(colour) : depth_given;
  std::error_code ec;
  if (fs::exists(colour, ec) && !fs::exists(depth, ec))
    throw InputError(colour, "has no depth image " + depth.filename().string() + " beside it",
                     "an RGB-D pair needs <stem>_depth.png beside <stem>.png, or give the depth image explicitly");
  return depth;
}

void checkCameraSize(const fs::path& depth, const RasterImage& d, const CameraIntrinsics& camera) {
  if (camera.width != 0 && (camera.width != d.width || camera.height != d.height))
    throw InputError(depth, "is " + std::to_string(d.width) + "x" + std::to_string(d.height) + " but the camera is " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height),
                     "give the camera file of the camera that took it");
}

InputError noValidDepth(const fs::path& depth) {
  return InputError(depth, "has no valid depth (every pixel is 0)", "check that this is the frame's depth image");
}

}  // namespace

LoadedCloud loadRgbdPair(const fs::path& colour, const fs::path& depth_given, const CameraIntrinsics& camera,
                         bool read_colour) {
  const fs::path depth = pairedDepthPath(colour, depth_given);
  // The two images are decoded at once, the colour on a thread of its own: some 60 % and 40 % of
  // reading a frame, most of it inflating. A damaged colour image is reported first, as when they
  // were read in turn.
  std::future<RasterImage> colour_job;
  if (read_colour)
    colour_job = std::async(std::launch::async, [&colour] {
      return lowerExtension(colour) == ".png" ? readPng(colour, PngTarget::kRgb8) : readJpeg(colour);
    });
  RasterImage d, rgb;
  std::exception_ptr depth_error;
  try {
    d = readPng(depth, PngTarget::kDepth16);
  } catch (...) {
    depth_error = std::current_exception();
  }
  if (read_colour) rgb = colour_job.get();
  if (depth_error) std::rethrow_exception(depth_error);
  if (!read_colour) rgb.width = d.width, rgb.height = d.height, rgb.bytes.assign(std::size_t{d.width} * d.height * 3, 255);
  if (rgb.width != d.width || rgb.height != d.height)
    throw InputError(depth, "is " + std::to_string(d.width) + "x" + std::to_string(d.height) + " but its colour image " +
                                colour.filename().string() + " is " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height),
                     "the depth image must be registered to the colour image, pixel for pixel");
  checkCameraSize(depth, d, camera);

  LoadedCloud out;
  out.format = "rgbd-pair";
  out.frame_conversion = "depth image -> optical (pinhole)";
  out.has_color = read_colour;
  out.depth_image = depth;
  out.camera = camera;
  out.cloud.reset(new Cloud);
  Cloud& c = *out.cloud;
  // Each point is constructed once, with its values: resize() default-constructed all of them
  // first, a second pass over the 10 MB of a 640x480 frame (6 % of ccvfh-segment's perf samples
  // on a Washington frame).
  c.points.reserve(std::size_t{d.width} * d.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t v = 0; v < d.height; ++v) {
    for (std::uint32_t u = 0; u < d.width; ++u) {
      const std::size_t i = std::size_t{v} * d.width + u;
      float x = nan, y = nan, z = nan;
      const std::uint16_t raw = d.words[i];
      if (raw != 0) {
        camera.backProject(u, v, raw, x, y, z);
        ++out.finite_points;
      }
      c.points.emplace_back(x, y, z, rgb.bytes[3 * i], rgb.bytes[3 * i + 1], rgb.bytes[3 * i + 2]);
    }
  }
  c.width = d.width;
  c.height = d.height;
  c.is_dense = false;
  if (out.finite_points == 0) throw noValidDepth(depth);
  return out;
}

PixelPoints loadDepthPoints(const fs::path& colour, const fs::path& depth_given, const CameraIntrinsics& camera) {
  const fs::path depth = pairedDepthPath(colour, depth_given);
  const RasterImage d = readPng(depth, PngTarget::kDepth16);
  checkCameraSize(depth, d, camera);
  PixelPoints out;
  out.width = d.width;
  out.height = d.height;
  const std::size_t pixels = std::size_t{d.width} * d.height;
  out.points.reserve(pixels);
  out.at_pixel.reserve(pixels);
  std::size_t valid = 0;
  for (std::uint32_t v = 0; v < d.height; ++v) {
    for (std::uint32_t u = 0; u < d.width; ++u) {
      const std::uint16_t raw = d.words[std::size_t{v} * d.width + u];
      std::int32_t at = -1;
      if (raw != 0) {
        float x, y, z;
        camera.backProject(u, v, raw, x, y, z);
        ++valid;
        // As a cloud reader keeps its finite points: a depth scale so small that z overflows is not one.
        if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) {
          at = static_cast<std::int32_t>(out.points.size());
          out.points.emplace_back(x, y, z);
        }
      }
      out.at_pixel.push_back(at);
    }
  }
  if (valid == 0) throw noValidDepth(depth);
  return out;
}

}  // namespace ccvfh::io
