#include "segment/pixel_normals.hpp"

#include <algorithm>
#include <cmath>

#include "io/finite_point.hpp"

namespace ccvfh::segment {
namespace {

// Summed-area table of x, y, z and count over the finite points of a window of the frame,
// coordinates relative to the window's first point so that double sums stay exact enough.
struct Integral {
  int u0 = 0, v0 = 0, w = 0, h = 0;
  std::vector<Eigen::Vector4d> s;  // (w+1) x (h+1)
  Eigen::Vector4d rect(int a0, int b0, int a1, int b1) const {  // inclusive frame pixels, clamped
    a0 = std::max(a0 - u0, 0); b0 = std::max(b0 - v0, 0);
    a1 = std::min(a1 - u0, w - 1); b1 = std::min(b1 - v0, h - 1);
    if (a0 > a1 || b0 > b1) return Eigen::Vector4d::Zero();
    const int W = w + 1;
    return s[(b1 + 1) * W + (a1 + 1)] - s[b0 * W + (a1 + 1)] - s[(b1 + 1) * W + a0] + s[b0 * W + a0];
  }
};

Integral integrate(const io::Cloud& cloud, int u0, int v0, int u1, int v1) {
  Integral in;
  in.u0 = u0; in.v0 = v0;
  in.w = u1 - u0 + 1;
  in.h = v1 - v0 + 1;
  const int W = in.w + 1, fw = static_cast<int>(cloud.width);
  in.s.assign(static_cast<std::size_t>(W) * (in.h + 1), Eigen::Vector4d::Zero());
  for (int v = 0; v < in.h; ++v) {
    Eigen::Vector4d row = Eigen::Vector4d::Zero();
    for (int u = 0; u < in.w; ++u) {
      const auto& p = cloud[(v + v0) * fw + (u + u0)];
      if (io::finitePoint(p)) row += Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      in.s[(v + 1) * W + (u + 1)] = in.s[v * W + (u + 1)] + row;
    }
  }
  return in;
}

// Pixels with a wanted pixel at most `margin` away in their row or column. The removed table is
// most of a frame, and no caller asks for a normal farther from a kept pixel than that.
std::vector<char> nearWanted(const std::vector<char>& wanted, int w, int h, int margin) {
  std::vector<char> near(wanted.size(), 0);
  auto sweep = [&](int start, int step, int count) {
    int last = -margin - 1;  // position of the latest wanted pixel seen
    for (int k = 0; k < count; ++k) {
      if (wanted[start + k * step]) last = k;
      if (k - last <= margin) near[start + k * step] = 1;
    }
    last = count + margin;
    for (int k = count - 1; k >= 0; --k) {
      if (wanted[start + k * step]) last = k;
      if (last - k <= margin) near[start + k * step] = 1;
    }
  };
  for (int v = 0; v < h; ++v) sweep(v * w, 1, w);
  for (int u = 0; u < w; ++u) sweep(u, w, h);
  return near;
}

}  // namespace

NormalImage computeNormals(const io::Cloud& cloud, int r, const std::vector<char>& wanted, int margin) {
  NormalImage ni;
  ni.width = static_cast<int>(cloud.width);
  ni.height = static_cast<int>(cloud.height);
  const int w = ni.width, h = ni.height;
  int bu0 = w, bv0 = h, bu1 = -1, bv1 = -1;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (wanted[v * w + u]) {
        bu0 = std::min(bu0, u); bu1 = std::max(bu1, u);
        bv0 = std::min(bv0, v); bv1 = std::max(bv1, v);
      }
  if (bu1 < 0) return ni;
  ni.u0 = std::max(0, bu0 - margin); ni.v0 = std::max(0, bv0 - margin);
  ni.u1 = std::min(w - 1, bu1 + margin); ni.v1 = std::min(h - 1, bv1 + margin);
  const int ww = ni.u1 - ni.u0 + 1, wh = ni.v1 - ni.v0 + 1;
  ni.normal.assign(static_cast<std::size_t>(ww) * wh, Eigen::Vector3f::Zero());
  ni.valid_.assign(static_cast<std::size_t>(ww) * wh, 0);
  // The sums need the window's own neighbours too.
  const Integral in = integrate(cloud, std::max(0, ni.u0 - r), std::max(0, ni.v0 - r), std::min(w - 1, ni.u1 + r),
                                std::min(h - 1, ni.v1 + r));
  const std::vector<char> near = nearWanted(wanted, w, h, margin);
  for (int v = ni.v0; v <= ni.v1; ++v) {
    for (int u = ni.u0; u <= ni.u1; ++u) {
      if (!near[v * w + u]) continue;
      const auto& p = cloud[v * w + u];
      if (!io::finitePoint(p)) continue;
      const Eigen::Vector3d c(p.x, p.y, p.z);
      // A side whose mean is far from the centre in depth straddles a jump: use the centre.
      const double jump = 4.0 * r * p.z / 570.3 + 0.02;
      auto side = [&](int a0, int b0, int a1, int b1) -> Eigen::Vector3d {
        const Eigen::Vector4d s = in.rect(a0, b0, a1, b1);
        if (s[3] < 1) return c;
        const Eigen::Vector3d m = s.head<3>() / s[3];
        return std::abs(m.z() - c.z()) > jump ? c : m;
      };
      const int q = std::max(1, r / 2);
      const Eigen::Vector3d tx = side(u + 1, v - q, u + r, v + q) - side(u - r, v - q, u - 1, v + q);
      const Eigen::Vector3d ty = side(u - q, v + 1, u + q, v + r) - side(u - q, v - r, u + q, v - 1);
      Eigen::Vector3d nrm = tx.cross(ty);
      const double len = nrm.norm();
      if (!(len > 1e-12)) continue;
      nrm /= len;
      if (nrm.dot(c) > 0) nrm = -nrm;  // towards the camera
      const std::size_t k = static_cast<std::size_t>(v - ni.v0) * ww + (u - ni.u0);
      ni.normal[k] = nrm.cast<float>();
      ni.valid_[k] = 1;
    }
  }
  return ni;
}

}  // namespace ccvfh::segment
