#pragma once
// RGB-D image pairs (a colour PNG or JPEG and a 16-bit depth PNG, registered to it) as organised
// clouds: the format of the Washington RGB-D Scenes, TUM RGB-D, Redwood and YCB-Video datasets
// and of the RealSense and Azure Kinect recorders. docs/pipeline.md, "RGB-D pairs".
#include <filesystem>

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

}  // namespace ccvfh::io
