#pragma once
// Reading and writing point clouds. One reader serves every PCD this project meets: PCL's own
// files (ascii, binary, binary_compressed), Kinect frames with NaNs, the mOSD labelled scenes and
// the Washington RGB-D point-cloud release (see ../shared/data/real/README.md for its traps).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "io/camera_intrinsics.hpp"

namespace ccvfh::io {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

struct LoadedCloud {
  Cloud::Ptr cloud;                // camera optical frame (x right, y down, z forward), metres
  bool has_color = false;          // false: every point is painted white (255,255,255)
  bool has_labels = false;         // a "label" field was present (mOSD ground truth)
  std::vector<std::uint32_t> labels;  // per point, same order as cloud, when has_labels
  bool has_pixels = false;         // Washington imX/imY were present, or the frame pixels of a
                                   // Washington image frame (washington_images.hpp)
  std::vector<std::int32_t> pixel_x, pixel_y;  // per point, when has_pixels
  std::string format;              // "pcd", "washington-pcd", "rgbd-pair", "washington-crop" or
                                   // "washington-frame" (washington_images.hpp)
  std::string frame_conversion;    // "none", "washington (x, y, z) -> optical (x, -z, y)" or
                                   // "depth image -> optical (pinhole)"
  std::filesystem::path depth_image;  // "rgbd-pair" and the Washington images: the depth image
  CameraIntrinsics camera;            // the same: the camera that turned it into points
  std::size_t finite_points = 0;
};

// How to read an input that is not a PCD: the colour half of an RGB-D pair (rgbd_pair.hpp).
struct LoadOptions {
  std::filesystem::path depth;  // empty: the Washington rule, <stem>_depth.png beside <stem>.png
  CameraIntrinsics camera;      // default: Kinect v1 as in the Washington datasets
  // false: the pair's colour image is not decoded (has_color false, every point white), for a
  // reader that needs the points only; it is some 60 % of reading a PNG frame (perf samples of
  // ccvfh-segment on a table_1 frame).
  bool colour = true;
};

// Loads any supported PCD into XYZRGB, or, for a .png/.jpg/.jpeg path, the RGB-D pair it is the
// colour half of (io::loadRgbdPair); a Washington crop (<frame>_crop.png) or full frame with its
// mask is the object's cloud (io::loadWashingtonImages), unless options.depth is given. Organised clouds keep width x height; invalid points are
// NaN in x, y and z. Throws InputError (one line: file, what, what to do) for anything it cannot
// read: missing, empty, truncated, garbage, no x/y/z fields.
LoadedCloud loadCloud(const std::filesystem::path& path, const LoadOptions& options = {});

// The same from the bytes of a PCD file; `name` is used in error messages (fuzzing, tests).
LoadedCloud parseCloud(const std::string& bytes, const std::string& name);

// Per-point labels of a PCD with a "label" field (labels.pcd or an mOSD scene).
struct LabelImage {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> labels;
};
LabelImage loadLabels(const std::filesystem::path& path);

// Binary PCD, written atomically.
void saveCloud(const std::filesystem::path& path, const Cloud& cloud);
// A window of an organised cloud's pixel grid; width 0: none (the cloud has no grid).
struct PixelWindow {
  std::uint32_t x = 0, y = 0, width = 0, height = 0;
};
// The points `indices` of `scene` as their own PCD: organised as `box` of scene's grid, every pixel of it that is
// not among them NaN (as PCL's organised tools cut a cloud), or, without a box, the points in the order given.
// The file saveCloud writes of that cut, without building the cut cloud first.
void saveCloudCut(const std::filesystem::path& path, const Cloud& scene, const std::vector<int>& indices,
                  const PixelWindow& box);
void saveLabels(const std::filesystem::path& path, const pcl::PointCloud<pcl::Label>& labels);

}  // namespace ccvfh::io
