#include "rgbd_input_options.hpp"

#include "io/camera_intrinsics.hpp"

namespace ccvfh::tools {

io::LoadOptions RgbdInputFlags::resolved() const {
  io::LoadOptions o;
  if (!camera.empty()) o.camera = io::readCameraIntrinsics(camera);
  o.depth = depth;
  return o;
}

void addRgbdInputOptions(CLI::App& app, RgbdInputFlags& flags, bool with_depth) {
  app.add_option("--camera", flags.camera,
                 "camera JSON for RGB-D image inputs {fx, fy, cx, cy, depth_scale[, width, height]}; "
                 "default Kinect v1: f 570.3, centre (320, 240), depth in mm");
  if (with_depth)
    app.add_option("--depth", flags.depth, "16-bit depth PNG of an RGB-D image input (default: <stem>_depth.png beside it)");
}

}  // namespace ccvfh::tools
