// The baseline of bench/process.sh: the segmentation of PCL's "Euclidean Cluster Extraction"
// tutorial as the program a PCL user would write, timed as a whole process like ccvfh-segment.
// Its steps and parameters follow the tutorial (pointclouds.org, segmentation/cluster_extraction):
// a 1 cm voxel grid, RANSAC planes (2 cm, 100 iterations) removed while more than 30 % of the points
// remain, then Euclidean clusters (2 cm, 100 to 25,000 points), each written as a PCD. The points
// are XYZRGB and the files binary, as ccvfh-segment writes them, so both programs do the same I/O.
// LEAF 0 skips the voxel grid: the same steps on the full-resolution frame (only its NaNs dropped,
// which SACSegmentation cannot take), the pipeline bench/segment times in one process and the one
// issue 16 timed as a program (1,077 ms at 175ebce).
//   pcl_tutorial_segment SCENE.pcd OUT_DIR [LEAF]   (LEAF in metres, default 0.01)
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <string>

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: pcl_tutorial_segment SCENE.pcd OUT_DIR [LEAF]\n");
    return 2;
  }
  float leaf = 0.01f;
  if (argc == 4) {
    char* end = nullptr;
    leaf = std::strtof(argv[3], &end);
    if (end == argv[3] || *end != '\0' || !(leaf >= 0)) {
      std::fprintf(stderr, "pcl_tutorial_segment: LEAF '%s' is not a size in metres (0 for no voxel grid)\n", argv[3]);
      return 2;
    }
  }
  Cloud::Ptr cloud(new Cloud);
  if (pcl::io::loadPCDFile(argv[1], *cloud) != 0) return 2;

  Cloud::Ptr filtered(new Cloud);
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
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(0.02);
  ec.setMinClusterSize(100);
  ec.setMaxClusterSize(25000);
  ec.setSearchMethod(tree);
  ec.setInputCloud(filtered);
  ec.extract(clusters);

  std::filesystem::create_directories(argv[2]);
  pcl::PCDWriter writer;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    Cloud object(*filtered, clusters[k].indices);
    writer.writeBinary(std::string(argv[2]) + "/cluster_" + std::to_string(k + 1) + ".pcd", object);
  }
  std::printf("%zu clusters\n", clusters.size());
  return 0;
}
