#pragma once
// Per-pixel surface normals of an organised cloud, for the organised path's crease, stack and
// occlusion tests.
#include <atomic>
#include <climits>
#include <condition_variable>
#include <mutex>
#include <vector>

#include <Eigen/Core>

#include "io/cloud_io.hpp"

namespace ccvfh::segment {

// Unit normals per pixel, oriented towards the camera; valid[i] is false where no normal could be
// estimated (NaN point, or too few finite neighbours).
// Only a window of the frame (the box around the pixels that matter, see computeNormals) is
// stored: a full-frame table of normals costs more in memory traffic than the whole segmentation.
struct NormalImage {
  int width = 0, height = 0;         // of the frame
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // stored window, inclusive
  std::vector<Eigen::Vector3f> normal;   // window-row-major
  std::vector<char> valid_;
  bool valid(int i) const {
    const int u = i % width, v = i / width;
    return u >= u0 && u <= u1 && v >= v0 && v <= v1 && valid_[(v - v0) * (u1 - u0 + 1) + (u - u0)];
  }
  const Eigen::Vector3f& at(int i) const {
    return normal[(i / width - v0) * (u1 - u0 + 1) + (i % width - u0)];
  }
  // The same by column and row: the pixel-link tests ask several times per pixel, and the index
  // form's division and remainder cost more than the test.
  bool valid(int u, int v) const {
    return u >= u0 && u <= u1 && v >= v0 && v <= v1 && valid_[(v - v0) * (u1 - u0 + 1) + (u - u0)];
  }
  const Eigen::Vector3f& at(int u, int v) const { return normal[(v - v0) * (u1 - u0 + 1) + (u - u0)]; }
};

// Normals from the average 3D gradient: the difference of the mean positions in the pixel windows
// to the right and left (below and above) of each pixel, means taken from integral images so the
// cost does not depend on the window (the idea of PCL's IntegralImageNormalEstimation
// AVERAGE_3D_GRADIENT, Holzer et al. 2012; written here, not copied). Window points farther
// than a depth-jump from the centre are not averaged in (they belong to another surface).
// Normals are computed at the `wanted` pixels and at those at most `margin` pixels from one along
// their row or column; every other pixel is not valid.
NormalImage computeNormals(const io::Cloud& cloud, int half_window, const std::vector<char>& wanted, int margin);

// How far computeNormals has come, for a reader on another thread: the rows of the frame up to
// done() are final (and the image's window is set), the others may still be written. Every row
// is final once computeNormals returns or throws.
class NormalRows {
 public:
  int done() const { return done_.load(std::memory_order_acquire); }
  void waitFor(int row) const {
    if (done() >= row) return;
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return done() >= row; });
  }
  void publish(int row) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.store(row, std::memory_order_release);
    }
    changed_.notify_all();
  }

 private:
  std::atomic<int> done_{-1};
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
};

// The same into `out`, row by row, each row published in `rows` as it is done (INT_MAX at the
// end): a reader that needs only the rows above its own (connectedParts) runs beside it.
void computeNormals(const io::Cloud& cloud, int half_window, const std::vector<char>& wanted, int margin,
                    NormalImage& out, NormalRows& rows);


}  // namespace ccvfh::segment
