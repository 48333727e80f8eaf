#include "segment/segmentation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "io/input_error.hpp"
#include "segment/captured_object.hpp"
#include "segment/methods.hpp"
#include "segment/pixel_grid.hpp"
#include "segment/stock_pcl_module.hpp"

namespace ccvfh::segment {

namespace {

// --capture: the capture's one object, or none with the reason as a warning.
void keepTheCapturedObject(const io::Cloud& cloud, Segmentation& seg, const SegmentOptions& opt) {
  if (seg.method != "organized" || !cloud.isOrganized() || cloud.height <= 1) {
    seg.warnings.push_back("--capture needs an organised frame and the organized method: every object is kept");
    return;
  }
  const CapturePick pick = pickCapturedObject(cloud, seg, opt, (cloud.width - 1) / 2.0, (cloud.height - 1) / 2.0);
  if (pick.indices.empty()) seg.warnings.push_back("--capture: no object picked: " + pick.reason);
  std::vector<std::vector<int>> kept;
  if (!pick.indices.empty()) kept.push_back(pick.indices);
  finaliseObjects(cloud, std::move(kept), seg);
}

}  // namespace

Segmentation segmentScene(const io::Cloud& cloud, const SegmentOptions& opt, const SceneWork& work) {
  opt.check();
  const bool any_finite = std::any_of(cloud.begin(), cloud.end(), [](const pcl::PointXYZRGB& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
  if (!any_finite)
    throw io::InputError("the cloud has no finite point (every x, y or z is NaN/inf)",
                         "give a scene with depth data");
  Segmentation seg;
  if (opt.method == "organized") {
    if (cloud.isOrganized() && cloud.height > 1) {
      seg = segmentOrganized(cloud, opt, work);
    } else if (const auto grid = recoverPixelGrid(cloud)) {
      seg = segmentOrganized(grid->cloud, opt, work);
      std::vector<std::vector<int>> clusters;
      for (const auto& o : seg.objects) {
        clusters.emplace_back();
        for (int i : o.indices) clusters.back().push_back(grid->source[i]);
      }
      finaliseObjects(cloud, std::move(clusters), seg);
      seg.warnings.insert(seg.warnings.begin(), "the cloud is not organised: its points lie on the pixel rays of a " +
                                                    std::to_string(grid->cloud.width) + "x" +
                                                    std::to_string(grid->cloud.height) +
                                                    " camera, segmented on that grid");
    } else {
      seg = stockPclSegmentation().ransac_euclidean(cloud, opt);
      seg.warnings.insert(seg.warnings.begin(),
                          "the cloud is not organised: --method organized fell back to ransac-euclidean");
    }
  } else {
    seg = stockPclSegmentation().ransac_euclidean(cloud, opt);
  }
  if (opt.capture) keepTheCapturedObject(cloud, seg, opt);
  if (!seg.support) seg.warnings.push_back("no support plane found");
  if (seg.objects.empty()) seg.warnings.push_back("no object found");
  return seg;
}

pcl::PointCloud<pcl::Label> labelCloud(const io::Cloud& cloud, const Segmentation& seg) {
  pcl::PointCloud<pcl::Label> labels;
  labels.width = cloud.width;
  labels.height = cloud.height;
  labels.is_dense = true;
  labels.points.resize(cloud.size());
  for (auto& l : labels.points) l.label = 0;
  for (std::size_t k = 0; k < seg.objects.size(); ++k)
    for (int i : seg.objects[k].indices) labels.points[i].label = static_cast<std::uint32_t>(k + 1);
  return labels;
}

void computeObjectGeometry(const io::Cloud& cloud, SegmentedObject& o) {
  if (o.indices.empty()) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3f lo = cloud[o.indices[0]].getVector3fMap(), hi = lo;
  for (int i : o.indices) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    mean += p.cast<double>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  mean /= static_cast<double>(o.indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : o.indices) {
    const Eigen::Vector3d d = cloud[i].getVector3fMap().cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(o.indices.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  o.centroid = mean.cast<float>();
  o.bbox_min = lo;
  o.bbox_max = hi;
  for (int r = 0; r < 3; ++r) {
    // Eigen sorts ascending; rows are stored descending. The sign is fixed (largest component
    // positive) so that the same cloud always gives the same axes.
    Eigen::Vector3d axis = es.eigenvectors().col(2 - r);
    Eigen::Index big = 0;
    axis.cwiseAbs().maxCoeff(&big);
    if (axis[big] < 0) axis = -axis;
    o.principal_axes.row(r) = axis.normalized().cast<float>().transpose();
    o.principal_variances[r] = static_cast<float>(std::max(0.0, es.eigenvalues()[2 - r]));
  }
}

void finaliseObjects(const io::Cloud& cloud, std::vector<std::vector<int>> clusters, Segmentation& seg) {
  for (auto& c : clusters)
    if (!std::is_sorted(c.begin(), c.end())) std::sort(c.begin(), c.end());
  std::sort(clusters.begin(), clusters.end(), [](const std::vector<int>& a, const std::vector<int>& b) {
    if (a.size() != b.size()) return a.size() > b.size();
    return a.front() < b.front();
  });
  seg.objects.clear();
  for (auto& c : clusters) {
    if (c.empty()) continue;
    SegmentedObject o;
    o.indices = std::move(c);
    computeObjectGeometry(cloud, o);
    seg.objects.push_back(std::move(o));
  }
}

}  // namespace ccvfh::segment
