// The seed paper's segmentation (section II.A): region of interest, RANSAC removal of the large
// plane(s), Euclidean cluster extraction, all on stock PCL so that the reproduction uses the
// method the paper describes.
#include <algorithm>
#include <cmath>

#include <pcl/filters/extract_indices.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include "segment/methods.hpp"

namespace ccvfh::segment {
namespace {

// PCL's SampleConsensusModel seeds its generator with a fixed 12345 (or the clock); --seed has to
// reach it, and rng_alg_ is the protected engine that getSamples() draws from.
class SeededPlaneModel : public pcl::SampleConsensusModelPlane<pcl::PointXYZRGB> {
 public:
  SeededPlaneModel(const io::Cloud::ConstPtr& cloud, const pcl::Indices& indices, std::uint64_t seed)
      : pcl::SampleConsensusModelPlane<pcl::PointXYZRGB>(cloud, indices, false) {
    rng_alg_.seed(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
  }
};

Eigen::Vector4f oriented(const Eigen::VectorXf& c) {
  Eigen::Vector4f v(c[0], c[1], c[2], c[3]);
  const float n = v.head<3>().norm();
  if (n > 0) v /= n;
  if (v[3] < 0) v = -v;  // normal towards the camera at the origin
  return v;
}

}  // namespace

Segmentation segmentRansacEuclidean(const io::Cloud& cloud, const SegmentOptions& opt) {
  Segmentation seg;
  seg.method = "ransac-euclidean";
  io::Cloud::Ptr shared(new io::Cloud(cloud));
  pcl::Indices remaining;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (inRoi(cloud[i], opt)) remaining.push_back(static_cast<int>(i));
  if (remaining.empty()) {
    seg.warnings.push_back("no finite point inside the region of interest");
    return seg;
  }

  for (int k = 0; k < opt.max_planes && remaining.size() >= 3; ++k) {
    pcl::SampleConsensusModelPlane<pcl::PointXYZRGB>::Ptr model(
        new SeededPlaneModel(shared, remaining, opt.seed + static_cast<std::uint64_t>(k)));
    pcl::RandomSampleConsensus<pcl::PointXYZRGB> ransac(model, opt.planeDistance("ransac-euclidean"));
    ransac.setMaxIterations(opt.plane_iterations);
    if (!ransac.computeModel()) break;
    pcl::Indices inliers;
    ransac.getInliers(inliers);
    Eigen::VectorXf coeff;
    ransac.getModelCoefficients(coeff);
    // The same least-squares refinement SACSegmentation applies with setOptimizeCoefficients.
    Eigen::VectorXf refined;
    model->optimizeModelCoefficients(inliers, coeff, refined);
    // PCL leaves the output short when the fit fails; oriented() reads four values.
    if (coeff.size() != 4) break;
    if (refined.size() != 4) refined = coeff;
    model->selectWithinDistance(refined, opt.planeDistance("ransac-euclidean"), inliers);
    if (inliers.size() < static_cast<std::size_t>(opt.min_plane_inliers)) break;
    seg.planes.push_back({oriented(refined), inliers.size()});
    std::vector<char> is_in(cloud.size(), 0);
    for (int i : inliers) is_in[i] = 1;
    pcl::Indices rest;
    for (int i : remaining)
      if (!is_in[i]) rest.push_back(i);
    remaining.swap(rest);
  }
  if (!seg.planes.empty()) {
    seg.support = seg.planes.front();
    // Keep only what lies above the support plane (towards the camera).
    const Eigen::Vector4f c = seg.support->coefficients;
    const float min_height = opt.minHeight("ransac-euclidean");
    pcl::Indices above;
    for (int i : remaining)
      if (c.head<3>().dot(cloud[i].getVector3fMap()) + c[3] > min_height) above.push_back(i);
    remaining.swap(above);
  }
  if (remaining.empty()) return seg;

  // Unsorted radius searches: clustering needs each neighbourhood, not its order, and sorting
  // hundreds of neighbours per point was more than half of this method's time (docs/segment.md). The clusters are the same
  // sets (finaliseObjects sorts their indices).
  pcl::search::KdTree<pcl::PointXYZRGB>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZRGB>(false));
  pcl::IndicesPtr idx(new pcl::Indices(remaining));
  tree->setInputCloud(shared, idx);
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(opt.cluster_tolerance);
  ec.setMinClusterSize(opt.min_cluster_size);
  ec.setMaxClusterSize(opt.max_cluster_size);
  ec.setSearchMethod(tree);
  ec.setInputCloud(shared);
  ec.setIndices(idx);
  std::vector<pcl::PointIndices> found;
  ec.extract(found);
  std::vector<std::vector<int>> clusters;
  for (auto& f : found) clusters.emplace_back(f.indices.begin(), f.indices.end());
  finaliseObjects(cloud, std::move(clusters), seg);
  return seg;
}

}  // namespace ccvfh::segment
