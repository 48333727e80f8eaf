#include "segment/pixel_normals.hpp"

#include <algorithm>
#include <cmath>

#include "io/finite_point.hpp"
#include "segment/pixel_mask.hpp"

namespace ccvfh::segment {
namespace {

// Summed-area table of x, y, z and count over the finite points of a window of the frame, in
// doubles. Only the last `kept` table rows are held, in a ring: the normals of frame row v read
// table rows v-r to v+r+1, so a few rows do instead of a table as large as the frame (10 MB of
// doubles). The sums are the same either way; the time per mOSD frame was the same within the
// machine's noise (docs/results/segmentation.md, "Measured"), the memory is what it saves.
class RollingIntegral {
 public:
  RollingIntegral(const io::Cloud& cloud, int u0, int v0, int u1, int v1, int kept)
      : cloud_(cloud), u0_(u0), v0_(v0), w_(u1 - u0 + 1), h_(v1 - v0 + 1), kept_(kept),
        s_(static_cast<std::size_t>(w_ + 1) * kept) {
    std::fill(s_.begin(), s_.begin() + (w_ + 1), Eigen::Vector4d::Zero());  // table row 0
  }

  // Table rows up to `b` (0..h; row b sums frame rows v0..v0+b-1) become readable, and rows
  // `kept` or more below it are forgotten.
  void advanceTo(int b) {
    b = std::min(b, h_);
    const int fw = static_cast<int>(cloud_.width);
    for (; done_ < b; ++done_) {
      const Eigen::Vector4d* above = row(done_);
      Eigen::Vector4d* out = &s_[static_cast<std::size_t>((done_ + 1) % kept_) * (w_ + 1)];
      out[0] = Eigen::Vector4d::Zero();
      // The row's running sums as four scalars: an Eigen::Vector4d built of each point went to
      // the stack as two halves and was read back whole, a stalled load (17 % of computeNormals'
      // perf samples). The same additions, in the same order.
      double sx = 0, sy = 0, sz = 0, sn = 0;
      const pcl::PointXYZRGB* p = &cloud_[(v0_ + done_) * fw + u0_];
      for (int u = 0; u < w_; ++u) {
        if (io::finitePoint(p[u])) sx += p[u].x, sy += p[u].y, sz += p[u].z, sn += 1.0;
        out[u + 1] = above[u + 1] + Eigen::Vector4d(sx, sy, sz, sn);
      }
    }
  }

  Eigen::Vector4d rect(int a0, int b0, int a1, int b1) const {  // inclusive frame pixels, clamped
    a0 = std::max(a0 - u0_, 0); b0 = std::max(b0 - v0_, 0);
    a1 = std::min(a1 - u0_, w_ - 1); b1 = std::min(b1 - v0_, h_ - 1);
    if (a0 > a1 || b0 > b1) return Eigen::Vector4d::Zero();
    const Eigen::Vector4d* top = row(b0);
    const Eigen::Vector4d* bottom = row(b1 + 1);
    return bottom[a1 + 1] - top[a1 + 1] - bottom[a0] + top[a0];
  }

 private:
  const Eigen::Vector4d* row(int b) const { return &s_[static_cast<std::size_t>(b % kept_) * (w_ + 1)]; }

  const io::Cloud& cloud_;
  int u0_, v0_, w_, h_, kept_;
  int done_ = 0;  // table rows 0..done_ are computed
  std::vector<Eigen::Vector4d> s_;
};

// Pixels of the window [u0, u1] x [v0, v1] with a wanted pixel at most `margin` away in their row
// or column, window-row-major. The removed table is most of a frame, and no caller asks for a
// normal farther from a kept pixel than that. Every wanted pixel lies in the window, at least
// `margin` from its edges unless the frame ends there. Columns are swept row by row, all at once:
// one column at a time touches a new cache line at every pixel.
std::vector<char> nearWanted(const std::vector<char>& wanted, int w, int u0, int v0, int u1, int v1, int margin) {
  const int ww = u1 - u0 + 1, wh = v1 - v0 + 1;
  std::vector<char> near(static_cast<std::size_t>(ww) * wh, 0);
  auto in = [&](int u, int v) { return wanted[static_cast<std::size_t>(v + v0) * w + (u + u0)] != 0; };
  for (int v = 0; v < wh; ++v) {
    char* out = &near[static_cast<std::size_t>(v) * ww];
    int last = -margin - 1;  // column of the latest wanted pixel seen in this row
    for (int u = 0; u < ww; ++u) {
      last = in(u, v) ? u : last;
      out[u] |= u - last <= margin;
    }
    last = ww + margin;
    for (int u = ww - 1; u >= 0; --u) {
      last = in(u, v) ? u : last;
      out[u] |= last - u <= margin;
    }
  }
  std::vector<int> last(static_cast<std::size_t>(ww), -margin - 1);  // latest wanted row per column
  for (int v = 0; v < wh; ++v)
    for (int u = 0; u < ww; ++u) {
      last[u] = in(u, v) ? v : last[u];
      near[static_cast<std::size_t>(v) * ww + u] |= v - last[u] <= margin;
    }
  std::fill(last.begin(), last.end(), wh + margin);
  for (int v = wh - 1; v >= 0; --v)
    for (int u = 0; u < ww; ++u) {
      last[u] = in(u, v) ? v : last[u];
      near[static_cast<std::size_t>(v) * ww + u] |= last[u] - v <= margin;
    }
  return near;
}

}  // namespace

NormalImage computeNormals(const io::Cloud& cloud, int r, const std::vector<char>& wanted, int margin) {
  NormalImage ni;
  NormalRows rows;
  computeNormals(cloud, r, wanted, margin, ni, rows);
  return ni;
}

void computeNormals(const io::Cloud& cloud, int r, const std::vector<char>& wanted, int margin, NormalImage& ni,
                    NormalRows& rows) {
  // Whatever happens, a reader waiting for a row is let go.
  struct AllDone {
    NormalRows& rows;
    ~AllDone() { rows.publish(INT_MAX); }
  } all_done{rows};
  ni.width = static_cast<int>(cloud.width);
  ni.height = static_cast<int>(cloud.height);
  const int w = ni.width, h = ni.height;
  int bu0 = w, bv0 = h, bu1 = -1, bv1 = -1;
  for (int v = 0; v < h; ++v) {  // each row's first and last wanted pixel, not every pixel
    const char* row = wanted.data() + static_cast<std::size_t>(v) * w;
    const int first = nextSet(row, 0, w);
    if (first == w) continue;
    int last = w - 1;
    while (!row[last]) --last;
    bu0 = std::min(bu0, first); bu1 = std::max(bu1, last);
    bv0 = std::min(bv0, v); bv1 = v;
  }
  if (bu1 < 0) return;
  ni.u0 = std::max(0, bu0 - margin); ni.v0 = std::max(0, bv0 - margin);
  ni.u1 = std::min(w - 1, bu1 + margin); ni.v1 = std::min(h - 1, bv1 + margin);
  const int ww = ni.u1 - ni.u0 + 1, wh = ni.v1 - ni.v0 + 1;
  ni.normal.assign(static_cast<std::size_t>(ww) * wh, Eigen::Vector3f::Zero());
  ni.valid_.assign(static_cast<std::size_t>(ww) * wh, 0);
  // The sums need the window's own neighbours too.
  const int iv0 = std::max(0, ni.v0 - r);
  RollingIntegral in(cloud, std::max(0, ni.u0 - r), iv0, std::min(w - 1, ni.u1 + r), std::min(h - 1, ni.v1 + r),
                     2 * r + 3);
  const std::vector<char> near = nearWanted(wanted, w, ni.u0, ni.v0, ni.u1, ni.v1, margin);
  rows.publish(ni.v0 - 1);  // the window is set; the rows above it hold no normal
  for (int v = ni.v0; v <= ni.v1; ++v) {
    in.advanceTo(v + r - iv0 + 1);  // the lowest table row this frame row reads
    const char* near_row = near.data() + static_cast<std::size_t>(v - ni.v0) * ww;
    for (int x = nextSet(near_row, 0, ww); x < ww; x = nextSet(near_row, x + 1, ww)) {
      const int u = ni.u0 + x;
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
    rows.publish(v);
  }
}

}  // namespace ccvfh::segment
