#include "io/washington_images.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "io/png_codec.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuseCompanion(const fs::path& file) {
  const std::string name = file.filename().string();
  std::string frame;
  if (cutSuffix(name, "_mask.png", frame))
    throw InputError(file, "is the mask of a Washington frame", "pass its colour image " + frame + ".png");
  if (!cutSuffix(name, "_depthcrop.png", frame)) cutSuffix(name, "_maskcrop.png", frame);
  throw InputError(file, "is the depth image or mask of a Washington crop", "pass its colour image " + frame + "_crop.png");
}

void requireBeside(const fs::path& colour, const fs::path& file, const std::string& what, const std::string& hint) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(colour, "has no " + what + " " + file.filename().string() + " beside it", hint);
}

std::string sizeText(std::uint32_t w, std::uint32_t h) { return std::to_string(w) + "x" + std::to_string(h); }

void requireSameSize(const RasterImage& image, const fs::path& file, const RasterImage& colour, const fs::path& colour_file) {
  if (image.width != colour.width || image.height != colour.height)
    throw InputError(file, "is " + sizeText(image.width, image.height) + " but its colour image " +
                               colour_file.filename().string() + " is " + sizeText(colour.width, colour.height),
                     "the frame's images must be registered to each other, pixel for pixel");
}

std::string_view trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

bool parsePixelNumber(std::string_view s, std::uint32_t& value) {
  s = trimmed(s);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// The dataset's masks leak at the silhouette: a few pixels of the background seen past the
// object's edge (on the shared real apple, 1.3 % of its mask lies 40 cm behind it, enough to make
// it 44 cm long). The object is the run of the mask's sorted depths around their median with no
// gap wider than kObjectDepthGap; the pixels beyond a wider gap are left out. Returns the run's
// nearest and farthest depth, in raw depth units.
// The gap, metres: narrower than the 30 cm and more from the real objects to the wall behind
// them; wider than any step between the sorted depths of one object (a synthetic food box seen at
// 1 m has a 52 mm step between its farthest pixels).
constexpr double kObjectDepthGap = 0.15;
std::pair<std::uint16_t, std::uint16_t> objectDepthRange(std::vector<std::uint16_t> depths, double depth_scale) {
  std::sort(depths.begin(), depths.end());
  const double gap = kObjectDepthGap * depth_scale;
  std::size_t lo = depths.size() / 2, hi = lo;
  while (lo > 0 && depths[lo] - depths[lo - 1] <= gap) --lo;
  while (hi + 1 < depths.size() && depths[hi + 1] - depths[hi] <= gap) ++hi;
  return {depths[lo], depths[hi]};
}

}  // namespace

CropCorner readCropLocation(const fs::path& path) {
  const std::string text = readFileBytes(path, "location file");
  const std::string_view line = trimmed(text);
  const auto comma = line.find(',');
  CropCorner c;
  if (comma == std::string_view::npos || !parsePixelNumber(line.substr(0, comma), c.x) || !parsePixelNumber(line.substr(comma + 1), c.y))
    throw InputError(path, "is not one line \"x,y\" of two pixel numbers", "a Washington _loc.txt holds where the crop's corner lies, e.g. 276,212");
  if (c.x == 0 || c.y == 0)
    throw InputError(path, "puts the crop's corner at column or row 0, outside the frame",
                     "the location counts from 1, as the dataset's MATLAB tools do");
  --c.x;
  --c.y;
  return c;
}

LoadedCloud loadWashingtonImages(const fs::path& colour, WashingtonImageForm form, const CameraIntrinsics& camera) {
  if (form == WashingtonImageForm::kCompanion) refuseCompanion(colour);
  if (form == WashingtonImageForm::kNone) throw std::logic_error("loadWashingtonImages: not a Washington frame");
  const bool crop = form == WashingtonImageForm::kCrop;
  const WashingtonFrameFiles f = washingtonFrameFiles(colour, form);
  std::error_code ec;
  if (!fs::exists(colour, ec)) readFileBytes(colour, "PNG image");  // its one-line "does not exist"
  requireBeside(colour, f.depth, "depth image", "a Washington frame needs its 16-bit depth image beside its colour image");
  requireBeside(colour, f.mask, "mask", "a Washington object frame needs the mask of the object's pixels beside it");
  if (crop)
    requireBeside(colour, f.location, "location file",
                  "a crop needs its _loc.txt to place it in the frame; without it the points cannot be made");
  const RasterImage rgb = readPng(colour, PngTarget::kRgb8);
  const RasterImage depth = readPng(f.depth, PngTarget::kDepth16);
  const RasterImage mask = readPng(f.mask, PngTarget::kMask8);
  requireSameSize(depth, f.depth, rgb, colour);
  requireSameSize(mask, f.mask, rgb, colour);
  CropCorner corner;
  if (crop) {
    corner = readCropLocation(f.location);
    const std::uint32_t frame_w = camera.width ? camera.width : 640, frame_h = camera.height ? camera.height : 480;
    if (std::uint64_t{corner.x} + rgb.width > frame_w || std::uint64_t{corner.y} + rgb.height > frame_h)
      throw InputError(f.location, "puts the " + sizeText(rgb.width, rgb.height) + " crop at (" + std::to_string(corner.x + 1) +
                                       ", " + std::to_string(corner.y + 1) + "), counting from 1, outside the " +
                                       sizeText(frame_w, frame_h) + " frame",
                       "check that the location belongs to this crop, or give the camera of a larger frame");
  } else if (camera.width != 0 && (camera.width != rgb.width || camera.height != rgb.height)) {
    throw InputError(colour, "is " + sizeText(rgb.width, rgb.height) + " but the camera is " + sizeText(camera.width, camera.height),
                     "give the camera file of the camera that took it");
  }

  LoadedCloud out;
  out.format = crop ? "washington-crop" : "washington-frame";
  out.frame_conversion = "depth image -> optical (pinhole)";
  out.has_color = true;
  out.has_pixels = true;
  out.depth_image = f.depth;
  out.camera = camera;
  out.cloud.reset(new Cloud);
  Cloud& c = *out.cloud;
  std::vector<std::uint16_t> masked_depths;
  std::size_t masked = 0;
  for (std::size_t i = 0; i < mask.bytes.size(); ++i) {
    masked += mask.bytes[i] != 0;
    if (mask.bytes[i] != 0 && depth.words[i] != 0) masked_depths.push_back(depth.words[i]);
  }
  if (masked == 0)
    throw InputError(f.mask, "has no object pixel (the mask is empty)", "the frame has no segmentation of the object; leave it out");
  if (masked_depths.empty())
    throw InputError(f.depth, "has no depth under the mask's " + std::to_string(masked) + " pixels (all 0)",
                     "check that this is the frame's depth image");
  const auto [near, far] = objectDepthRange(masked_depths, camera.depth_scale);
  for (std::uint32_t v = 0; v < rgb.height; ++v) {
    for (std::uint32_t u = 0; u < rgb.width; ++u) {
      const std::size_t i = std::size_t{v} * rgb.width + u;
      const std::uint16_t raw = depth.words[i];
      // Depth 0 is no return: the point-cloud release leaves these out too.
      if (mask.bytes[i] == 0 || raw == 0 || raw < near || raw > far) continue;
      const std::uint32_t fu = u + corner.x, fv = v + corner.y;
      pcl::PointXYZRGB& q = c.points.emplace_back();
      // As the point-cloud release makes its points, x = (imX - 320) y / f from the depth y as a
      // float: read with the camera that made them, both forms of a frame are then the same
      // points to the bit (not only a crop and its full frame).
      q.z = static_cast<float>(raw / camera.depth_scale);
      q.x = static_cast<float>((fu - camera.cx) * static_cast<double>(q.z) / camera.fx);
      q.y = static_cast<float>((fv - camera.cy) * static_cast<double>(q.z) / camera.fy);
      q.r = rgb.bytes[3 * i];
      q.g = rgb.bytes[3 * i + 1];
      q.b = rgb.bytes[3 * i + 2];
      out.pixel_x.push_back(static_cast<std::int32_t>(fu));
      out.pixel_y.push_back(static_cast<std::int32_t>(fv));
    }
  }
  c.width = static_cast<std::uint32_t>(c.points.size());
  c.height = 1;
  c.is_dense = true;
  out.finite_points = c.points.size();
  return out;
}

}  // namespace ccvfh::io
