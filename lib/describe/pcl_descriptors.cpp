// The stock-PCL descriptors: the baseline our CVFH is compared with, and the descriptors we do
// not reimplement (OUR-CVFH, ESF, GASD colour). Every estimator is a local object: PCL's keep
// state in members, so one per call is what makes them usable from many threads.
#include <cmath>
#include <mutex>

#include <pcl/features/cvfh.h>
#include <pcl/features/esf.h>
#include <pcl/features/gasd.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/our_cvfh.h>
#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include "describe/stock_pcl_module.hpp"

namespace ccvfh::describe::pcl_stock {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const Surface& s) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  c->points.reserve(s.points.size());
  for (const auto& p : s.points) c->points.emplace_back(p.x(), p.y(), p.z());
  c->width = static_cast<std::uint32_t>(c->points.size());
  c->height = 1;
  c->is_dense = true;
  return c;
}

pcl::PointCloud<pcl::Normal>::Ptr stockNormals(const pcl::PointCloud<pcl::PointXYZ>::Ptr& c,
                                               const pcl::search::KdTree<pcl::PointXYZ>::Ptr& tree, float radius) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;  // single-threaded (not the OMP variant)
  ne.setInputCloud(c);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(radius);
  pcl::PointCloud<pcl::Normal>::Ptr n(new pcl::PointCloud<pcl::Normal>);
  ne.compute(*n);
  return n;
}

// PCL's VFH/CVFH put NaN normals through integer casts: keep only points with a normal.
void dropNanNormals(pcl::PointCloud<pcl::PointXYZ>::Ptr& c, pcl::PointCloud<pcl::Normal>::Ptr& n) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c2(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr n2(new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < c->size(); ++i) {
    const auto& m = (*n)[i];
    if (!std::isfinite(m.normal_x) || !std::isfinite(m.normal_y) || !std::isfinite(m.normal_z) ||
        !std::isfinite(m.curvature))
      continue;
    c2->push_back((*c)[i]);
    n2->push_back(m);
  }
  c = c2;
  n = n2;
}

// CVFHEstimation and OURCVFHEstimation share the smooth-region settings but no base class.
template <typename Estimator>
pcl::PointCloud<pcl::VFHSignature308> computeRegions(Estimator& est, const pcl::PointCloud<pcl::PointXYZ>::Ptr& c,
                                                     const pcl::PointCloud<pcl::Normal>::Ptr& n, const CvfhOptions& opt) {
  est.setInputCloud(c);
  est.setInputNormals(n);
  est.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  est.setEPSAngleThreshold(opt.eps_angle);
  est.setCurvatureThreshold(opt.curvature_threshold);
  est.setClusterTolerance(opt.cluster_tolerance);
  est.setRadiusNormals(opt.region_normal_radius);
  est.setMinPoints(opt.min_region_points);
  est.setNormalizeBins(true);
  pcl::PointCloud<pcl::VFHSignature308> sigs;
  est.compute(sigs);
  return sigs;
}

CvfhHistogram toHistogram(const pcl::VFHSignature308& sig) {
  CvfhHistogram h{};
  for (std::size_t i = 0; i < kCvfhSize; ++i) h[i] = sig.histogram[i];
  return h;
}

}  // namespace

std::vector<CvfhHistogram> cvfh(const Surface& s, float normal_radius, const CvfhOptions& opt,
                                std::vector<std::size_t>* region_sizes) {
  auto c = toPcl(s);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  auto n = stockNormals(c, tree, normal_radius);
  dropNanNormals(c, n);
  std::vector<CvfhHistogram> out;
  if (c->size() < 2) return out;
  pcl::CVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> est;
  for (const auto& sig : computeRegions(est, c, n, opt)) out.push_back(toHistogram(sig));
  // PCL does not expose region sizes: the reductions see equal weights.
  if (region_sizes) region_sizes->assign(out.size(), 1);
  return out;
}

CvfhHistogram vfh(const Surface& s, float normal_radius) {
  auto c = toPcl(s);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  auto n = stockNormals(c, tree, normal_radius);
  dropNanNormals(c, n);
  if (c->size() < 2) return CvfhHistogram{};
  tree.reset(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> est;
  est.setInputCloud(c);
  est.setInputNormals(n);
  est.setSearchMethod(tree);
  est.setNormalizeBins(true);
  est.setNormalizeDistance(true);
  est.setFillSizeComponent(true);
  pcl::PointCloud<pcl::VFHSignature308> sigs;
  est.compute(sigs);
  return sigs.empty() ? CvfhHistogram{} : toHistogram(sigs[0]);
}

std::vector<CvfhHistogram> ourCvfh(const Surface& s, const SurfaceNormals& normals, const CvfhOptions& opt,
                                   std::vector<std::size_t>* region_sizes) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr n(new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!normals.finite(i)) continue;
    const auto& p = s.points[i];
    const auto& m = normals.normal[i];
    c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    n->push_back(pcl::Normal(m.x(), m.y(), m.z(), normals.curvature[i]));
  }
  std::vector<CvfhHistogram> out;
  if (c->size() < 2) return out;
  pcl::OURCVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> est;
  const auto sigs = computeRegions(est, c, n, opt);
  std::vector<pcl::PointIndices> clusters;
  est.getClusterIndices(clusters);
  for (const auto& sig : sigs) out.push_back(toHistogram(sig));
  if (region_sizes) {
    region_sizes->assign(out.size(), 1);
    // OUR-CVFH may emit several signatures per region (one per disambiguated axis); sizes are
    // only meaningful when they correspond one to one.
    if (clusters.size() == out.size())
      for (std::size_t i = 0; i < out.size(); ++i) (*region_sizes)[i] = clusters[i].indices.size();
  }
  return out;
}

std::vector<float> esf(const Surface& s) {
  // ESFEstimation calls srand(time) and rand(): process-wide state, so one at a time.
  static std::mutex rand_mutex;
  auto c = toPcl(s);
  pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> est;
  est.setInputCloud(c);
  pcl::PointCloud<pcl::ESFSignature640> sigs;
  {
    std::lock_guard<std::mutex> lock(rand_mutex);
    est.compute(sigs);
  }
  if (sigs.empty()) return std::vector<float>(640, 0.0f);
  return std::vector<float>(sigs[0].histogram, sigs[0].histogram + 640);
}

std::vector<float> gasdColor(const io::LoadedCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr c(new pcl::PointCloud<pcl::PointXYZRGBA>);
  for (const auto& p : cloud.cloud->points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    pcl::PointXYZRGBA q;
    q.x = p.x; q.y = p.y; q.z = p.z;
    q.r = p.r; q.g = p.g; q.b = p.b; q.a = 255;
    c->push_back(q);
  }
  if (c->size() < 3) throw UnusableCloud("has fewer than 3 finite points (gasd-color needs >= 3)");
  pcl::GASDColorEstimation<pcl::PointXYZRGBA, pcl::GASDSignature984> est;
  est.setInputCloud(c);
  pcl::PointCloud<pcl::GASDSignature984> sigs;
  est.compute(sigs);
  if (sigs.empty()) throw UnusableCloud("pcl::GASDColorEstimation returned no histogram");
  return std::vector<float>(sigs[0].histogram, sigs[0].histogram + 984);
}

}  // namespace ccvfh::describe::pcl_stock
