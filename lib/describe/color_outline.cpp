#include "describe/color_outline.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "describe/surface.hpp"
#include "io/finite_point.hpp"

namespace ccvfh::describe {

io::Cloud colorInterior(const io::LoadedCloud& cloud, int pixels) {
  io::Cloud all;
  for (const auto& p : cloud.cloud->points)
    if (io::finitePoint(p)) all.push_back(p);
  if (pixels <= 0) return all;
  const Surface s = finiteSurface(cloud, true);
  if (!s.hasPixels() || s.pixel_x.size() != all.size()) return all;
  // Plain variables, not structured bindings: C++17 does not let a lambda capture those (clang refuses).
  const std::int64_t x0 = *std::min_element(s.pixel_x.begin(), s.pixel_x.end());
  const std::int64_t x1 = *std::max_element(s.pixel_x.begin(), s.pixel_x.end());
  const std::int64_t y0 = *std::min_element(s.pixel_y.begin(), s.pixel_y.end());
  const std::int64_t y1 = *std::max_element(s.pixel_y.begin(), s.pixel_y.end());
  const std::int64_t w = x1 - x0 + 1, h = y1 - y0 + 1;
  if (w <= 0 || h <= 0 || w * h > 16 * 1024 * 1024) return all;  // not an image region
  // Occupied pixels with a one-pixel empty border, so that erosion needs no bounds checks.
  const std::int64_t stride = w + 2;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(stride * (h + 2)), 0), next;
  const auto at = [&](std::size_t i) { return (s.pixel_y[i] - y0 + 1) * stride + (s.pixel_x[i] - x0 + 1); };
  for (std::size_t i = 0; i < all.size(); ++i) mask[static_cast<std::size_t>(at(i))] = 1;
  for (int pass = 0; pass < pixels; ++pass) {
    next = mask;
    for (std::int64_t y = 1; y <= h; ++y)
      for (std::int64_t x = 1; x <= w; ++x) {
        const std::int64_t c = y * stride + x;
        if (!mask[c]) continue;
        for (std::int64_t dy = -1; dy <= 1 && next[c]; ++dy)
          for (std::int64_t dx = -1; dx <= 1; ++dx)
            if (!mask[c + dy * stride + dx]) { next[c] = 0; break; }
      }
    mask.swap(next);
  }
  io::Cloud inside;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (mask[static_cast<std::size_t>(at(i))]) inside.push_back(all.points[i]);
  if (inside.size() < 20 || inside.size() * 4 < all.size()) return all;
  return inside;
}

}  // namespace ccvfh::describe
