#pragma once
// --camera (and, for a single scene, --depth): how a tool reads RGB-D pairs (io::LoadOptions).
#include <string>

#include <CLI/CLI.hpp>

#include "io/cloud_io.hpp"

namespace ccvfh::tools {

struct RgbdInputFlags {
  std::string camera;  // camera JSON; empty: Kinect v1 (Washington datasets)
  std::string depth;   // depth PNG of the single RGB-D input; empty: <stem>_depth.png
  // Reads the camera file (InputError, exit 2, when it is bad).
  io::LoadOptions resolved() const;
};

void addRgbdInputOptions(CLI::App& app, RgbdInputFlags& flags, bool with_depth);

}  // namespace ccvfh::tools
