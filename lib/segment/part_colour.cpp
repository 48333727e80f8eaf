#include "segment/part_colour.hpp"

namespace ccvfh::segment {

Eigen::Vector2f meanChromaticity(const io::Cloud& cloud, const std::vector<int>& part) {
  double r = 0, g = 0, b = 0;
  for (int i : part) {
    r += cloud[i].r;
    g += cloud[i].g;
    b += cloud[i].b;
  }
  const double sum = r + g + b;
  if (sum <= 0) return Eigen::Vector2f(1.0f / 3, 1.0f / 3);  // black: no colour to tell apart
  return Eigen::Vector2f(static_cast<float>(r / sum), static_cast<float>(g / sum));
}

}  // namespace ccvfh::segment
