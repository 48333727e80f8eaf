// Side by side with the real Washington sample: do the synthetic clouds look like what the
// Kinect delivered? Prints a comparison table and asserts loose, meaningful bounds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "io/cloud_io.hpp"
#include "io/kinect_noise.hpp"
#include "synth/catalogue.hpp"
#include "synth/kinect_model.hpp"
#include "synth/object_set.hpp"
#include "support/test_support.hpp"

namespace ccvfh::synth {
namespace {
namespace fs = std::filesystem;

struct CloudStats {
  std::size_t points = 0;
  double depth_min = 0, depth_max = 0, depth_median = 0;
  double hue_median = 0, sat_mean = 0, val_mean = 0, val_p5 = 0, val_p95 = 0, channel_std = 0;
  double plane_residual_mm = 0;  // median RMS of 5x5-pixel local plane fits (sensor noise)
};

void toHsv(double r, double g, double b, double& h, double& s, double& v) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  v = mx;
  s = mx > 0 ? d / mx : 0;
  if (d == 0) h = 0;
  else if (mx == r) h = 60 * std::fmod((g - b) / d + 6, 6.0);
  else if (mx == g) h = 60 * ((b - r) / d + 2);
  else h = 60 * ((r - g) / d + 4);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

CloudStats measure(const fs::path& file) {
  const io::LoadedCloud lc = io::loadCloud(file);
  CloudStats s;
  const auto& c = *lc.cloud;
  s.points = c.size();
  std::vector<double> depth, hue, val;
  double sat = 0, g_sum = 0, g_sq = 0;
  std::map<std::pair<int, int>, double> grid;
  for (std::size_t i = 0; i < c.size(); ++i) {
    depth.push_back(c[i].z);
    double h, sa, v;
    toHsv(c[i].r / 255.0, c[i].g / 255.0, c[i].b / 255.0, h, sa, v);
    hue.push_back(h);
    val.push_back(v);
    sat += sa;
    g_sum += c[i].g;
    g_sq += double(c[i].g) * c[i].g;
    grid[{lc.pixel_x[i], lc.pixel_y[i]}] = c[i].z;
  }
  const double n = static_cast<double>(c.size());
  s.depth_min = percentile(depth, 0);
  s.depth_max = percentile(depth, 1);
  s.depth_median = percentile(depth, 0.5);
  s.hue_median = percentile(hue, 0.5);
  s.sat_mean = sat / n;
  s.val_mean = 0;
  for (double v : val) s.val_mean += v / n;
  s.val_p5 = percentile(val, 0.05);
  s.val_p95 = percentile(val, 0.95);
  s.channel_std = std::sqrt(std::max(0.0, g_sq / n - (g_sum / n) * (g_sum / n)));
  std::vector<double> res;
  int k = 0;
  for (const auto& [px, z0] : grid) {
    if (k++ % 5) continue;
    Eigen::MatrixXd A(25, 3);
    Eigen::VectorXd b(25);
    int m = 0;
    bool smooth = true;
    for (int du = -2; du <= 2; ++du)
      for (int dv = -2; dv <= 2; ++dv) {
        auto it = grid.find({px.first + du, px.second + dv});
        if (it == grid.end()) continue;
        if (std::abs(it->second - z0) > 0.02) smooth = false;
        A.row(m) << 1, du, dv;
        b(m++) = it->second;
      }
    if (m < 20 || !smooth) continue;
    const Eigen::MatrixXd Am = A.topRows(m);
    const Eigen::VectorXd bm = b.head(m);
    const Eigen::Vector3d x = Am.colPivHouseholderQr().solve(bm);
    res.push_back(std::sqrt((Am * x - bm).squaredNorm() / m) * 1000);
  }
  s.plane_residual_mm = res.empty() ? 0 : percentile(res, 0.5);
  return s;
}

void printRow(const std::string& name, const CloudStats& s) {
  std::printf("%-24s %7zu  %5.3f %5.3f %5.3f  %5.0f  %4.2f  %4.2f [%4.2f %4.2f]  %5.1f  %5.2f\n", name.c_str(), s.points,
              s.depth_min, s.depth_median, s.depth_max, s.hue_median, s.sat_mean, s.val_mean, s.val_p5, s.val_p95,
              s.channel_std, s.plane_residual_mm);
}

TEST(Realism, SyntheticCapturesLookLikeTheRealWashingtonSample) {
  CCVFH_REQUIRE_REAL_DATA(real, "wrgbd-sample/banana_1_1_1.pcd");
  test::ScratchDir dir;
  ObjectSetOptions o;
  o.output = dir / "set";
  o.frames_per_video = 1;
  o.max_instances = 1;
  generateObjectSet(o);
  const CloudStats banana = measure(real);
  std::printf("%-24s %7s  %5s %5s %5s  %5s  %4s  %4s %11s  %5s  %5s\n", "cloud", "points", "zmin", "zmed", "zmax", "hue",
              "S", "V", "V p5-p95", "G std", "noise mm");
  printRow("REAL banana_1_1_1", banana);
  for (const auto& e : fs::recursive_directory_iterator(o.output / "rgbd-dataset")) {
    if (e.path().extension() != ".pcd") continue;
    const CloudStats s = measure(e.path());
    printRow(e.path().stem().string(), s);
    const bool fruit = e.path().string().find("_box") == std::string::npos;
    // Sizes: a fruit at 0.6-1 m covers a few thousand pixels, like the banana's 3,534.
    if (fruit) {
      EXPECT_GT(s.points, banana.points / 5) << e.path();
      EXPECT_LT(s.points, banana.points * 3) << e.path();
    } else {
      EXPECT_LT(s.points, 60000u) << e.path();
    }
    // Depth: the dataset's turntable range, and an object's depth extent (plus stray support
    // pixels) of at most ~0.4 m.
    EXPECT_GT(s.depth_min, 0.5) << e.path();
    EXPECT_LT(s.depth_max, 1.6) << e.path();
    EXPECT_LT(s.depth_max - s.depth_min, 0.45) << e.path();
    // Noise: the local plane-fit residual of the real sensor (~0.5 mm at 0.65 m) within a factor
    // of 3 either way: millimetre steps, disparity quantisation, axial noise.
    EXPECT_GT(s.plane_residual_mm, banana.plane_residual_mm / 3) << e.path();
    EXPECT_LT(s.plane_residual_mm, banana.plane_residual_mm * 3) << e.path();
    // Colour: shading spreads V as on the real object (banana p5-p95 spans ~0.3), and no
    // channel is flat (sensor noise, texture).
    EXPECT_GT(s.val_p95 - s.val_p5, 0.1) << e.path();
    EXPECT_GT(s.channel_std, 5.0) << e.path();
    EXPECT_GT(s.sat_mean, 0.1) << e.path();
  }
}

TEST(Realism, ShapeOverlapsWhereThePaperSaysItDoes) {
  const auto models = table1Models(1);
  auto range = [&](const std::string& cat, double& lo, double& hi) {
    lo = 1e9;
    hi = 0;
    for (const auto& m : models)
      if (m.category == cat) {
        const double d = m.shape->dimensions().x();
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
  };
  auto overlap = [&](const std::string& a, const std::string& b) {
    double alo, ahi, blo, bhi;
    range(a, alo, ahi);
    range(b, blo, bhi);
    const double inter = std::min(ahi, bhi) - std::max(alo, blo);
    return inter / std::min(ahi - alo, bhi - blo);
  };
  // Diameters drawn for the instances: apple/tomato and lime/orange share most of their range.
  EXPECT_GT(overlap("apple", "tomato"), 0.5);
  EXPECT_GT(overlap("lime", "orange"), 0.3);
}

TEST(Realism, HueSeparatesLimeFromOrangeAndTomatoFromApple) {
  test::ScratchDir dir;
  ObjectSetOptions o;
  o.output = dir / "set";
  o.categories = {"apple", "tomato", "lime", "orange"};
  o.frames_per_video = 1;
  o.max_instances = 3;
  generateObjectSet(o);
  std::map<std::string, std::vector<double>> yellow_green_share;  // share of points with hue 35-160 deg
  std::map<std::string, std::vector<double>> hue;
  for (const auto& e : fs::recursive_directory_iterator(o.output / "rgbd-dataset")) {
    if (e.path().extension() != ".pcd") continue;
    const std::string cat = e.path().parent_path().parent_path().filename().string();
    const io::LoadedCloud lc = io::loadCloud(e.path());
    double share = 0;
    for (const auto& p : *lc.cloud) {
      double h, s, v;
      toHsv(p.r / 255.0, p.g / 255.0, p.b / 255.0, h, s, v);
      if (h > 35 && h < 160 && s > 0.25) share += 1;
    }
    yellow_green_share[cat].push_back(share / static_cast<double>(lc.cloud->size()));
    hue[cat].push_back(measure(e.path()).hue_median);
  }
  for (double h : hue["lime"]) EXPECT_GT(h, 60);
  for (double h : hue["orange"]) EXPECT_LT(h, 45);
  // Tomatoes are nearly all red; apples carry yellow-green ground colour.
  const double tomato_max = *std::max_element(yellow_green_share["tomato"].begin(), yellow_green_share["tomato"].end());
  double apple_mean = 0;
  for (double s : yellow_green_share["apple"]) apple_mean += s / yellow_green_share["apple"].size();
  std::printf("yellow-green share: apple mean %.2f, tomato max %.2f\n", apple_mean, tomato_max);
  EXPECT_GT(apple_mean, tomato_max);
}

TEST(KinectModel, AxialNoiseFollowsNguyen2012) {
  EXPECT_NEAR(io::kinectAxialSigma(1.0, 0), 0.0012 + 0.0019 * 0.36, 1e-12);
  EXPECT_LT(io::kinectAxialSigma(0.7, 0), io::kinectAxialSigma(1.5, 0));
  EXPECT_LT(io::kinectAxialSigma(1.0, 0.2), io::kinectAxialSigma(1.0, 1.2));
}

TEST(KinectModel, FlatWallShowsDisparityStepsAndMillimetres) {
  // A wall 1 m ahead, seen straight on: every depth is a whole millimetre near a disparity step
  // z = f b / (k / 8) (Khoshelham & Elberink 2012), and the spread is a few millimetres.
  BoxParams bp;
  bp.size = {2, 0.01, 2};
  const BoxShape wall(bp);
  PlacedShape ps;
  ps.shape = &wall;
  ps.translation = Vec3(0, 1.0 + 0.005, -1.0);
  SupportPlane none;
  none.x0 = none.x1 = none.y0 = none.y1 = 0;  // no support
  const CameraPose cam = CameraPose::lookAt(Vec3(0, 0, 0), Vec3(0, 1, 0));
  const RenderedFrame f = renderFrame({ps}, none, cam, Intrinsics{}, Lighting{}, SensorModel{}, {280, 200, 360, 280}, 5);
  double sum = 0, sq = 0, n = 0;
  std::set<long> distinct_mm;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (std::isnan(f.depth[i])) continue;
    const double z = f.depth[i];
    EXPECT_NEAR(z * 1000, std::round(z * 1000), 1e-3);
    distinct_mm.insert(std::lround(z * 1000));
    sum += z;
    sq += z * z;
    n += 1;
  }
  ASSERT_GT(n, 6000);
  const double sd = std::sqrt(sq / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sum / n, 1.0, 0.004);
  EXPECT_GT(sd, 0.0005);
  EXPECT_LT(sd, 0.004);
  // Disparity steps at 1 m are 2.9 mm apart: consecutive depths reported differ by 2 mm or more.
  ASSERT_GE(distinct_mm.size(), 2u);
  for (auto it = std::next(distinct_mm.begin()); it != distinct_mm.end(); ++it) EXPECT_GE(*it - *std::prev(it), 2);
}

}  // namespace
}  // namespace ccvfh::synth
