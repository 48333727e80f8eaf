// Segmentation speed: the PCL tutorial pipeline ("Euclidean Cluster Extraction" tutorial at full
// resolution: SACSegmentation RANSAC plane, 100 iterations, 2 cm; ExtractIndices; KdTree +
// EuclideanClusterExtraction 2 cm, min 100) against ccvfh-segment's default, in one process on the
// same real Kinect frames, one thread, PCD decoding excluded. Prints per-frame medians and ratio,
// and the default against the former thresholds (2 cm band, no support outline).
// Usage: bench_segment [DATA_DIR] [--frames N]   (DATA_DIR defaults to ../shared/data/real)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <pcl/filters/extract_indices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "io/cloud_io.hpp"
#include "segment/segmentation.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::size_t tutorialPipeline(const ccvfh::io::Cloud::ConstPtr& scene) {
  using P = pcl::PointXYZRGB;
  // The tutorial filters NaNs implicitly (its input comes through VoxelGrid); we keep the full
  // resolution and drop only the NaNs, which SACSegmentation cannot take.
  pcl::PointCloud<P>::Ptr cloud(new pcl::PointCloud<P>);
  for (const auto& p : *scene)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) cloud->push_back(p);
  pcl::SACSegmentation<P> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(100);
  seg.setDistanceThreshold(0.02);
  pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
  pcl::ModelCoefficients::Ptr coefficients(new pcl::ModelCoefficients);
  seg.setInputCloud(cloud);
  seg.segment(*inliers, *coefficients);
  pcl::PointCloud<P>::Ptr rest(new pcl::PointCloud<P>);
  pcl::ExtractIndices<P> extract;
  extract.setInputCloud(cloud);
  extract.setIndices(inliers);
  extract.setNegative(true);
  extract.filter(*rest);
  pcl::search::KdTree<P>::Ptr tree(new pcl::search::KdTree<P>);
  tree->setInputCloud(rest);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<P> ec;
  ec.setClusterTolerance(0.02);
  ec.setMinClusterSize(100);
  ec.setMaxClusterSize(25000000);
  ec.setSearchMethod(tree);
  ec.setInputCloud(rest);
  ec.extract(clusters);
  return clusters.size();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path dir = CCVFH_SHARED_REAL_DIR;
  std::size_t max_frames = 1000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) max_frames = std::strtoul(argv[++i], nullptr, 10);
    else dir = a;
  }
  std::vector<std::filesystem::path> files;
  for (int i = 0; i < 45; ++i) files.push_back(dir / "mosd-learn" / ("learn" + std::to_string(i) + ".pcd"));
  files.push_back(dir / "pcl/milk_cartoon_all_small_clorox.pcd");
  files.push_back(dir / "pcl/frame_20121214T142255.814212.pcd");
  files.push_back(dir / "pcl/frame_20121214T142256.068683.pcd");
  std::vector<double> ours_ms, former_ms, tutorial_ms;
  const ccvfh::segment::SegmentOptions opt;  // the default method and thresholds
  // The thresholds before issue 15 (2 cm band, no support outline): what the narrower band and the
  // outline cost, measured in the same run as the rest.
  ccvfh::segment::SegmentOptions former;
  former.plane_distance = 0.02f;
  former.min_height = 0.01f;
  former.within_support = false;
  for (const auto& f : files) {
    if (ours_ms.size() >= max_frames) break;
    if (!std::filesystem::exists(f)) continue;
    const ccvfh::io::LoadedCloud lc = ccvfh::io::loadCloud(f);  // decoding is not timed
    if (!lc.cloud->isOrganized() || lc.cloud->width != 640 || lc.cloud->height != 480) continue;
    auto t0 = Clock::now();
    const auto seg = ccvfh::segment::segmentScene(*lc.cloud, opt);
    auto t1 = Clock::now();
    const std::size_t tut = tutorialPipeline(lc.cloud);
    auto t2 = Clock::now();
    ccvfh::segment::segmentScene(*lc.cloud, former);
    auto t3 = Clock::now();
    ours_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    tutorial_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    former_ms.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
    std::printf("%-40s ours %7.1f ms (%zu objects)   tutorial %7.1f ms (%zu clusters)\n",
                f.filename().c_str(), ours_ms.back(), seg.objects.size(), tutorial_ms.back(), tut);
  }
  if (ours_ms.empty()) {
    std::printf("bench_segment: no 640x480 frame found under %s (real captures are not in the repository); skipped\n",
                dir.c_str());
    return 0;
  }
  const double o = median(ours_ms), t = median(tutorial_ms);
  std::printf("\n%zu frames, one thread, PCD decoding excluded\n", ours_ms.size());
  std::printf("median per frame: ccvfh-segment default %.1f ms, PCL tutorial pipeline %.1f ms, ratio %.1fx\n", o, t,
              t / o);
  const double fm = median(former_ms);
  std::printf("median per frame: ccvfh-segment with the former 2 cm band and no outline %.1f ms (default / former %.2f)\n",
              fm, o / fm);
  return 0;
}
