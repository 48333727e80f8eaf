#pragma once
// A frame built pixel by pixel for the rules of lib/segment that read points and normals: the
// normals are given, not estimated, so a test states exactly the surface a rule sees.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/cloud_io.hpp"
#include "segment/pixel_normals.hpp"

namespace ccvfh::segment::testing {

struct HandMadeFrame {
  io::Cloud cloud;
  NormalImage normals;
  std::vector<std::vector<int>> parts;
};

// An organised cols x rows frame of default points, a normal window over all of it (normals to
// be pushed in row order) and `parts` empty parts.
inline HandMadeFrame handMadeFrame(int cols, int rows, std::size_t parts) {
  HandMadeFrame f;
  f.cloud.width = static_cast<std::uint32_t>(cols);
  f.cloud.height = static_cast<std::uint32_t>(rows);
  f.cloud.resize(static_cast<std::size_t>(cols) * rows);
  f.normals.width = cols;
  f.normals.height = rows;
  f.normals.u1 = cols - 1;
  f.normals.v1 = rows - 1;
  f.parts.resize(parts);
  return f;
}

}  // namespace ccvfh::segment::testing
