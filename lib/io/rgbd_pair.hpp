#pragma once
// RGB-D image pairs (a colour PNG or JPEG and a 16-bit depth PNG, registered to it) as organised
// clouds: the format of the Washington RGB-D Scenes, TUM RGB-D, Redwood and YCB-Video datasets
// and of the RealSense and Azure Kinect recorders. docs/pipeline.md, "RGB-D pairs".
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "io/camera_intrinsics.hpp"
#include "io/cloud_io.hpp"

namespace ccvfh::io {

// True for .png, .jpg and .jpeg (any case): a path that loadCloud reads as the colour half of a pair.
bool isColourImagePath(const std::filesystem::path& path);

// The Washington naming rule: `<stem>_depth.png` beside `<stem>.png` (or `.jpg`).
std::filesystem::path depthImagePathFor(const std::filesystem::path& colour);

// An organised width x height cloud in the camera's optical frame (x right, y down, z forward,
// metres): pixel (u, v) with depth d > 0 becomes z = d / depth_scale, x = (u - cx) z / fx,
// y = (v - cy) z / fy, coloured by the colour image's pixel; depth 0 (no return) is NaN.
// `depth` empty means depthImagePathFor(colour). Throws InputError (one line) for a colour image
// without its depth, a depth image that is not 16-bit, images of different sizes, a depth image
// with no non-zero pixel, or the depth image given as the colour image. With `read_colour` false
// the colour image is not decoded (nor its size checked): every point is white, has_color false.
LoadedCloud loadRgbdPair(const std::filesystem::path& colour, const std::filesystem::path& depth,
                         const CameraIntrinsics& camera, bool read_colour = true);

// The finite points of a cloud on a pixel grid, in the cloud's order (row by row), without its
// NaNs, and for each pixel (row-major) the index of its point, -1 for none; at_pixel is empty for
// a cloud that is not on a grid.
struct PixelPoints {
  std::uint32_t width = 0, height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::int32_t> at_pixel;
};

// The finite points of loadRgbdPair(colour, depth, camera, false), the same floats in the same
// order, with the same errors, without building its cloud: for a reader that needs the points
// only, that cloud and its white colours were 10.7 MB of fresh pages for a 640x480 frame, more
// than the decoding cost (ccvfh-grasp's perf samples on a table_1 frame).
PixelPoints loadDepthPoints(const std::filesystem::path& colour, const std::filesystem::path& depth,
                            const CameraIntrinsics& camera);

}  // namespace ccvfh::io
