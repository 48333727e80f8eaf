#include "io/camera_intrinsics.hpp"

#include <cmath>

#include "io/input_error.hpp"
#include "io/json_file.hpp"

namespace ccvfh::io {

void CameraIntrinsics::check(const std::filesystem::path& source) const {
  const auto bad = [&](const char* what) { throw InputError(source, what, "see docs/pipeline.md, RGB-D pairs"); };
  if (!(std::isfinite(fx) && fx > 0 && std::isfinite(fy) && fy > 0)) bad("fx and fy must be > 0 pixels");
  if (!(std::isfinite(cx) && std::isfinite(cy))) bad("cx and cy must be finite");
  if (!(std::isfinite(depth_scale) && depth_scale > 0)) bad("depth_scale must be > 0 (depth units per metre: 1000 for mm)");
  if ((width == 0) != (height == 0)) bad("give both width and height, or neither");
}

nlohmann::json CameraIntrinsics::toJson() const {
  nlohmann::json j = {{"fx", fx}, {"fy", fy}, {"cx", cx}, {"cy", cy}, {"depth_scale", depth_scale}};
  if (width > 0) {
    j["width"] = width;
    j["height"] = height;
  }
  return j;
}

CameraIntrinsics readCameraIntrinsics(const std::filesystem::path& path) { return cameraFromJson(readJsonFile(path), path); }

CameraIntrinsics cameraFromJson(const nlohmann::json& j, const std::filesystem::path& path) {
  if (!j.is_object()) throw InputError(path, "is not a JSON object", "expected {\"fx\": ..., \"fy\": ..., \"cx\": ..., \"cy\": ..., \"depth_scale\": ...}");
  for (const auto& [key, value] : j.items()) {
    static const char* kKeys[] = {"fx", "fy", "cx", "cy", "depth_scale", "width", "height"};
    bool known = false;
    for (const char* k : kKeys) known = known || key == k;
    if (!known) throw InputError(path, "unknown key \"" + key + "\"", "the keys are fx fy cx cy depth_scale width height");
  }
  CameraIntrinsics c;
  c.fx = requireKey<double>(j, "fx", path);
  c.fy = requireKey<double>(j, "fy", path);
  c.cx = requireKey<double>(j, "cx", path);
  c.cy = requireKey<double>(j, "cy", path);
  c.depth_scale = requireKey<double>(j, "depth_scale", path);
  if (j.contains("width")) c.width = requireKey<std::uint32_t>(j, "width", path);
  if (j.contains("height")) c.height = requireKey<std::uint32_t>(j, "height", path);
  c.check(path);
  return c;
}

}  // namespace ccvfh::io
