#include "lib/segment/synthetic_scene.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

namespace ccvfh::test {
namespace {

// Ray/axis-aligned-box slab test in table coordinates; returns the entry distance or +inf.
float hitBox(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  float t0 = 0, t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-9f) {
      if (o[a] < lo[a] || o[a] > hi[a]) return INFINITY;
      continue;
    }
    float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return INFINITY;
  }
  return t0 > 0 ? t0 : INFINITY;
}

}  // namespace

SyntheticScene renderScene(int width, int height, const std::vector<SyntheticBox>& boxes,
                           const std::vector<SyntheticCylinder>& cylinders, float noise_sigma, std::uint64_t seed) {
  // Table frame: x right, y up (height), z away from the camera along the table.
  // Camera at height 0.8, looking 45 degrees down; optical frame x right, y down, z forward.
  const float f = 570.3f * width / 640.0f, cx = width / 2.0f, cy = height / 2.0f;
  const float pitch = static_cast<float>(M_PI) / 4;
  const Eigen::Vector3f cam(0, 0.8f, 0);
  // Optical axes expressed in the table frame.
  const Eigen::Vector3f ox(1, 0, 0);
  const Eigen::Vector3f oz(0, -std::sin(pitch), std::cos(pitch));
  const Eigen::Vector3f oy = ox.cross(oz);  // down the table, as a camera held upright sees it
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  SyntheticScene s;
  s.cloud.reset(new io::Cloud);
  s.cloud->width = width;
  s.cloud->height = height;
  s.cloud->is_dense = false;
  s.cloud->resize(static_cast<std::size_t>(width) * height);
  s.truth.assign(s.cloud->size(), 0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3f dir = (ox * ((u - cx) / f) + oy * ((v - cy) / f) + oz).normalized();
      float best = INFINITY;
      std::uint32_t label = 0;
      std::uint8_t r = 0, g = 0, b = 0;
      if (dir.y() < 0) {
        const float t = -cam.y() / dir.y();
        const Eigen::Vector3f p = cam + t * dir;
        if (std::abs(p.x()) < 0.8f && p.z() > 0.3f && p.z() < 1.6f) {
          best = t; label = 1; r = 180; g = 150; b = 110;
        }
      }
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        const auto& bx = boxes[k];
        const float t = hitBox(cam, dir, {bx.cx - bx.half_x, bx.base, bx.cz - bx.half_z},
                               {bx.cx + bx.half_x, bx.base + bx.height, bx.cz + bx.half_z});
        if (t < best) { best = t; label = static_cast<std::uint32_t>(10 * (k + 2) + 1); r = bx.r; g = bx.g; b = bx.b; }
      }
      for (std::size_t k = 0; k < cylinders.size(); ++k) {
        const auto& c = cylinders[k];
        // Side: (o + t d - c) in xz has radius r.
        const float ox_ = cam.x() - c.cx, oz_ = cam.z() - c.cz;
        const float A = dir.x() * dir.x() + dir.z() * dir.z(), B = 2 * (ox_ * dir.x() + oz_ * dir.z()),
                    C = ox_ * ox_ + oz_ * oz_ - c.radius * c.radius;
        const float disc = B * B - 4 * A * C;
        float t = INFINITY;
        if (disc >= 0) {
          const float ts = (-B - std::sqrt(disc)) / (2 * A);
          const float y = cam.y() + ts * dir.y();
          if (ts > 0 && y >= 0 && y <= c.height) t = ts;
        }
        const float tt = (c.height - cam.y()) / dir.y();  // top cap
        const Eigen::Vector3f pt = cam + tt * dir;
        if (tt > 0 && tt < t && std::hypot(pt.x() - c.cx, pt.z() - c.cz) <= c.radius) t = tt;
        if (t < best) {
          best = t;
          label = static_cast<std::uint32_t>(10 * (boxes.size() + k + 2) + 1);
          r = c.r; g = c.g; b = c.b;
        }
      }
      auto& q = (*s.cloud)[v * width + u];
      if (!std::isfinite(best)) {
        q.x = q.y = q.z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const Eigen::Vector3f rel = best * dir;
      float z = rel.dot(oz);
      z += noise_sigma * noise(rng);
      q.z = z;
      q.x = (u - cx) / f * z;
      q.y = (v - cy) / f * z;
      q.r = r; q.g = g; q.b = b;
      s.truth[v * width + u] = label;
    }
  }
  return s;
}

SyntheticScene defaultScene() {
  return renderScene(320, 240,
                     {{-0.15f, 0.9f, 0.05f, 0.04f, 0.12f, 0, 200, 30, 30},
                      {0.12f, 1.0f, 0.06f, 0.05f, 0.08f, 0, 30, 30, 200}},
                     {{0.0f, 0.75f, 0.035f, 0.10f, 30, 200, 30}}, 0.001f);
}

}  // namespace ccvfh::test
