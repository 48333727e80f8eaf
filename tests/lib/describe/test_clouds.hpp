#pragma once
// Generated object clouds for the describe tests: a box corner (three faces) next to a
// cylinder, about 0.8 m in front of the camera, coloured per face.
#include <cmath>
#include <cstdint>
#include <random>

#include "describe/normals.hpp"
#include "describe/surface.hpp"
#include "io/cloud_io.hpp"

namespace ccvfh::describe::testdata {

inline io::LoadedCloud boxAndCylinder(float step = 0.004f, std::uint64_t seed = 1, bool with_nan = false) {
  io::LoadedCloud out;
  out.cloud.reset(new io::Cloud);
  out.has_color = true;
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.0005f);
  auto add = [&](float x, float y, float z, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    pcl::PointXYZRGB p;
    p.x = x + noise(rng); p.y = y + noise(rng); p.z = z + noise(rng);
    p.r = r; p.g = g; p.b = b;
    out.cloud->push_back(p);
  };
  const float z0 = 0.8f;
  for (float a = 0; a < 0.12f; a += step)
    for (float b = 0; b < 0.10f; b += step) {
      add(-0.15f + a, -0.05f + b, z0, 200, 30, 30);               // front face
      add(-0.15f + a, -0.05f, z0 + b, 30, 200, 30);               // top face
      add(-0.03f, -0.05f + b, z0 + a * 0.8f, 30, 30, 200);        // side face
    }
  const float r = 0.04f;
  for (float t = -1.3f; t < 1.3f; t += step / r)
    for (float h = 0; h < 0.15f; h += step)
      add(0.08f + r * std::sin(t), -0.07f + h, z0 - r * std::cos(t), 220, 200, 40);
  if (with_nan) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 50; ++i) {
      pcl::PointXYZRGB p;
      p.x = p.y = p.z = nan;
      out.cloud->push_back(p);
    }
  }
  out.cloud->width = static_cast<std::uint32_t>(out.cloud->size());
  out.cloud->height = 1;
  out.cloud->is_dense = !with_nan;
  out.finite_points = out.cloud->size() - (with_nan ? 50 : 0);
  out.format = "pcd";
  return out;
}

// How many points have both a pixel-grid and an exact normal, and how many of those agree within
// 8 degrees: the measure of the pixel-grid approximation (docs/describe.md, Speed).
struct NormalAgreement {
  std::size_t both = 0, good = 0;
};
inline NormalAgreement pixelVsExactNormals(const Surface& s, float radius) {
  const auto px = estimateNormals(s, {}, radius, NeighbourSearch::Mode::kPixel);
  const auto ex = estimateNormals(s, {}, radius, NeighbourSearch::Mode::kGrid);
  NormalAgreement a;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!px.finite(i) || !ex.finite(i)) continue;
    ++a.both;
    if (px.normal[i].dot(ex.normal[i]) > 0.99f) ++a.good;
  }
  return a;
}

}  // namespace ccvfh::describe::testdata
