// CVFH per object: the stock PCL path (pcl::NormalEstimation, single-threaded, kd-tree radius
// search + pcl::CVFHEstimation) against ours (lib/describe: grid or Washington pixel-grid
// normals + our CVFH), in one process on the same clouds, same parameters. Prints both times
// (best of --repeat runs) and their ratio per cloud, then the totals.
// Clouds: the real samples in ../shared/data/real (when present), among them the objects
// lib/segment cuts out of two organised mOSD Kinect frames (organised crops, as ccvfh-segment
// writes them), Washington-camera renderings of spheres and boxes with imX/imY (3,000 to 15,000
// points), and any PCD files given.
// Usage: describe_bench [--repeat N] [--max-files N] [FILE.pcd | FOLDER ...]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <pcl/features/cvfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include "describe/cvfh.hpp"
#include "describe/descriptor.hpp"
#include "io/cloud_io.hpp"
#include "segment/segmentation.hpp"
#include "segment/segments_file.hpp"

namespace {
using namespace ccvfh;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A sphere (shape 0) or a 90-degree wedge (shape 1, two box faces) seen by the Washington camera at `depth`, with
// pixel coordinates as the dataset stores them; depth quantised to 1 mm like the real files.
io::LoadedCloud render(int shape, float size, float depth) {
  io::LoadedCloud c;
  c.cloud.reset(new io::Cloud);
  c.has_color = c.has_pixels = true;
  const float f = describe::kWashingtonFocalPixels;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3f ray((u - 320) / f, (v - 240) / f, 1.0f);
      float z = -1;
      if (shape == 0) {
        const Eigen::Vector3f d = ray.normalized();
        const float b = d.z() * depth, disc = b * b - (depth * depth - size * size);
        if (disc >= 0) z = (d * (b - std::sqrt(disc))).z();
      } else {
        // Two faces of a box rotated 45 degrees about y, meeting in a vertical edge.
        const float x = ray.x() * depth, y = ray.y() * depth;
        if (std::fabs(x) < size && std::fabs(y) < size) z = depth - size + std::fabs(x);
      }
      if (z <= 0) continue;
      pcl::PointXYZRGB p;
      p.z = std::round(z * 1000.0f) / 1000.0f;
      p.x = ray.x() * p.z;
      p.y = ray.y() * p.z;
      p.r = 180; p.g = 60; p.b = 40;
      c.cloud->push_back(p);
      c.pixel_x.push_back(u);
      c.pixel_y.push_back(v);
    }
  c.finite_points = c.cloud->size();
  c.cloud->width = static_cast<std::uint32_t>(c.cloud->size());
  c.cloud->height = 1;
  return c;
}

template <typename F>
double bestSeconds(int repeat, F&& f) {
  double best = 1e30;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

std::size_t stockCvfh(const describe::Surface& s, const describe::DescribeOptions& opt) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : s.points) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(c);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(opt.normal_radius);
  pcl::PointCloud<pcl::Normal>::Ptr n(new pcl::PointCloud<pcl::Normal>);
  ne.compute(*n);
  pcl::CVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> est;
  est.setInputCloud(c);
  est.setInputNormals(n);
  est.setSearchMethod(tree);
  est.setEPSAngleThreshold(opt.cvfh.eps_angle);
  est.setCurvatureThreshold(opt.cvfh.curvature_threshold);
  est.setClusterTolerance(opt.cvfh.cluster_tolerance);
  est.setRadiusNormals(opt.cvfh.region_normal_radius);
  est.setMinPoints(opt.cvfh.min_region_points);
  est.setNormalizeBins(true);
  pcl::PointCloud<pcl::VFHSignature308> out;
  est.compute(out);
  return out.size();
}

std::size_t ourCvfh(const describe::Surface& s, const describe::DescribeOptions& opt, bool pixels) {
  const auto mode = describe::chooseMode(s, pixels);
  const auto normals = describe::estimateNormals(s, {}, opt.normal_radius, mode);
  return describe::computeCvfh(s, normals, opt.cvfh, mode).regions.size();
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::size_t max_files = 20;
  std::vector<std::pair<std::string, io::LoadedCloud>> clouds;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--max-files") && i + 1 < argc) max_files = std::strtoul(argv[++i], nullptr, 10);
    else if (fs::is_directory(argv[i])) {
      std::vector<fs::path> found;
      for (const auto& e : fs::recursive_directory_iterator(argv[i]))
        if (e.path().extension() == ".pcd") found.push_back(e.path());
      std::sort(found.begin(), found.end());
      // An even spread over the sorted list: every category, not only the first.
      const std::size_t step = std::max<std::size_t>(1, found.size() / std::max<std::size_t>(max_files, 1));
      for (std::size_t k = 0; k < found.size() && files.size() < max_files; k += step) files.push_back(found[k]);
    } else files.push_back(argv[i]);
  }
  const fs::path real = fs::path(CCVFH_REAL_DIR);
  for (const char* rel : {"wrgbd-sample/banana_1_1_1.pcd", "pcl/milk_color.pcd"})
    if (fs::exists(real / rel)) clouds.emplace_back(rel, io::loadCloud(real / rel));
  for (const char* rel : {"mosd-learn/learn0.pcd", "mosd-learn/learn36.pcd"}) {
    if (!fs::exists(real / rel)) continue;
    const io::LoadedCloud scene = io::loadCloud(real / rel);
    const segment::Segmentation seg = segment::segmentScene(*scene.cloud, segment::SegmentOptions{});
    for (std::size_t k = 0; k < seg.objects.size() && k < 3; ++k) {
      io::LoadedCloud obj;
      obj.cloud.reset(new io::Cloud(segment::objectCloud(*scene.cloud, seg.objects[k])));
      obj.has_color = true;
      clouds.emplace_back(std::string(rel) + " #" + std::to_string(k + 1), std::move(obj));
    }
  }
  clouds.emplace_back("sphere r=4cm at 0.8m", render(0, 0.04f, 0.8f));
  clouds.emplace_back("sphere r=6cm at 0.7m", render(0, 0.06f, 0.7f));
  clouds.emplace_back("wedge 6cm at 0.75m", render(1, 0.06f, 0.75f));
  clouds.emplace_back("wedge 9cm at 0.8m", render(1, 0.09f, 0.8f));
  for (const auto& f : files) clouds.emplace_back(f.filename().string(), io::loadCloud(f));

  describe::DescribeOptions opt;  // the defaults: normals 2 cm, PCL's CVFH test parameters
  std::printf("CVFH per object, best of %d; stock = pcl::NormalEstimation + pcl::CVFHEstimation\n", repeat);
  std::printf("%-34s %7s %5s %10s %10s %7s %10s %7s\n", "cloud", "points", "pix", "stock ms", "ours ms", "ratio",
              "exact ms", "ratio");
  double total_stock = 0, total_ours = 0, total_exact = 0;
  std::size_t n_washington = 0;
  for (const auto& [name, cloud] : clouds) {
    const describe::Surface s = describe::finiteSurface(cloud);
    std::size_t rs = 0, ro = 0, re = 0;
    const double ts = bestSeconds(repeat, [&] { rs = stockCvfh(s, opt); });
    const double to = bestSeconds(repeat, [&] { ro = ourCvfh(s, opt, true); });
    const double te = bestSeconds(repeat, [&] { re = ourCvfh(s, opt, false); });
    std::printf("%-34.34s %7zu %5s %10.2f %10.2f %6.1fx %10.2f %6.1fx   regions stock %zu ours %zu exact %zu\n",
                name.c_str(), s.points.size(), s.hasPixels() ? "yes" : "no", ts * 1e3, to * 1e3, ts / to, te * 1e3,
                ts / te, rs, ro, re);
    total_stock += ts; total_ours += to; total_exact += te;
    if (s.hasPixels()) ++n_washington;
  }
  std::printf("total: stock %.1f ms, ours %.1f ms (%.1fx), ours without pixel grid %.1f ms (%.1fx) over %zu clouds\n",
              total_stock * 1e3, total_ours * 1e3, total_stock / total_ours, total_exact * 1e3,
              total_stock / total_exact, clouds.size());
  return 0;
}
