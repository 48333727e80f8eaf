#pragma once
// The pinhole camera of an RGB-D pair: how a depth pixel becomes a point. The defaults are the
// Kinect v1 of the Washington RGB-D datasets (their depthToCloud: f = 570.3 px, centre (320, 240),
// depth in millimetres).
#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace ccvfh::io {

struct CameraIntrinsics {
  double fx = 570.3, fy = 570.3;  // focal lengths, pixels
  double cx = 320.0, cy = 240.0;  // principal point, pixels, 0-based (OpenCV's convention)
  // Depth units per metre, as Open3D's depth_scale: 1000 for millimetres (Kinect v1, RealSense
  // at its default 1 mm unit, Azure Kinect), 5000 for the TUM RGB-D benchmark.
  double depth_scale = 1000.0;
  // When non-zero, the images must have this size (a guard against the wrong camera file).
  std::uint32_t width = 0, height = 0;

  // Pixel (u, v) (0-based) with raw depth `raw` > 0 as a point of the optical frame (RGB-D
  // pairs; the Washington images follow their point-cloud release instead, washington_images.cpp).
  void backProject(double u, double v, std::uint16_t raw, float& x, float& y, float& z) const {
    const double d = raw / depth_scale;
    x = static_cast<float>((u - cx) * d / fx);
    y = static_cast<float>((v - cy) * d / fy);
    z = static_cast<float>(d);
  }

  // Throws InputError naming `source` when a value is unusable (f <= 0, depth_scale <= 0, ...).
  void check(const std::filesystem::path& source) const;
  nlohmann::json toJson() const;
};

// Reads {"fx", "fy", "cx", "cy", "depth_scale"[, "width", "height"]}; every key but width and
// height is required, and unknown keys are refused (a typo must not silently use a default).
CameraIntrinsics readCameraIntrinsics(const std::filesystem::path& path);
// The same from JSON already read (segments.json "input"."camera"); `source` names it in errors.
CameraIntrinsics cameraFromJson(const nlohmann::json& j, const std::filesystem::path& source);

}  // namespace ccvfh::io
