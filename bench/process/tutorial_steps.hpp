#pragma once
// The steps a PCL user writes from PCL's tutorials, shared by the baseline programs of
// bench/process.sh so that each is timed with exactly the same code:
//  - the "Euclidean Cluster Extraction" tutorial (pointclouds.org, segmentation/cluster_extraction):
//    a voxel grid (LEAF, 1 cm in the tutorial; 0 skips it and only drops the NaNs that
//    SACSegmentation cannot take), RANSAC planes (2 cm, 100 iterations) removed while more than
//    30 % of the points remain, then Euclidean clusters (2 cm, 100 to 25,000 points);
//  - stock CVFH of one object: NormalEstimation with a 2 cm radius on a k-d tree, CVFHEstimation
//    with PCL's defaults and normalised bins.
#include <cmath>
#include <vector>

#include <pcl/ModelCoefficients.h>
#include <pcl/features/cvfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace tutorial {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

// The tutorial's segmentation: the remaining cloud (planes removed) and its clusters' indices.
inline std::vector<pcl::PointIndices> clusters(const Cloud::ConstPtr& cloud, float leaf, Cloud::Ptr& filtered) {
  filtered.reset(new Cloud);
  if (leaf > 0) {
    pcl::VoxelGrid<pcl::PointXYZRGB> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(*filtered);
  } else {
    for (const auto& p : *cloud)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) filtered->push_back(p);
  }
  pcl::SACSegmentation<pcl::PointXYZRGB> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(100);
  sac.setDistanceThreshold(0.02);
  const std::size_t all = filtered->size();
  while (filtered->size() > 0.3 * all) {
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coefficients;
    sac.setInputCloud(filtered);
    sac.segment(*inliers, coefficients);
    if (inliers->indices.empty()) break;
    pcl::ExtractIndices<pcl::PointXYZRGB> extract;
    extract.setInputCloud(filtered);
    extract.setIndices(inliers);
    extract.setNegative(true);
    Cloud::Ptr rest(new Cloud);
    extract.filter(*rest);
    filtered.swap(rest);
  }
  pcl::search::KdTree<pcl::PointXYZRGB>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZRGB>);
  tree->setInputCloud(filtered);
  std::vector<pcl::PointIndices> out;
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(0.02);
  ec.setMinClusterSize(100);
  ec.setMaxClusterSize(25000);
  ec.setSearchMethod(tree);
  ec.setInputCloud(filtered);
  ec.extract(out);
  return out;
}

// Stock CVFH of one object (NaNs dropped first); empty when PCL finds no region.
inline pcl::PointCloud<pcl::VFHSignature308> stockCvfh(const pcl::PointCloud<pcl::PointXYZ>& raw) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::Indices finite;
  pcl::removeNaNFromPointCloud(raw, *cloud, finite);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(0.02);
  ne.compute(*normals);
  pcl::CVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> cvfh;
  cvfh.setInputCloud(cloud);
  cvfh.setInputNormals(normals);
  cvfh.setSearchMethod(tree);
  cvfh.setNormalizeBins(true);
  pcl::PointCloud<pcl::VFHSignature308> out;
  cvfh.compute(out);
  return out;
}

}  // namespace tutorial
