// The baseline of bench/process.sh: stock PCL CVFH of one object as the program a PCL user would
// write (pcl::io::loadPCDFile, NormalEstimation with a 2 cm radius on a k-d tree, CVFHEstimation
// with PCL's defaults and normalised bins), timed as a whole process like ccvfh-describe. Writes
// the first region's 308 bins as one CSV row.
//   pcl_cvfh_describe OBJECT.pcd OUT.csv
#include <cmath>
#include <cstdio>
#include <fstream>

#include <pcl/features/cvfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/filter.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pcl_cvfh_describe OBJECT.pcd OUT.csv\n");
    return 2;
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr raw(new pcl::PointCloud<pcl::PointXYZ>), cloud(new pcl::PointCloud<pcl::PointXYZ>);
  if (pcl::io::loadPCDFile(argv[1], *raw) != 0) return 2;
  pcl::Indices finite;
  pcl::removeNaNFromPointCloud(*raw, *cloud, finite);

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
  if (out.empty()) return 1;

  std::ofstream csv(argv[2]);
  for (int i = 0; i < 308; ++i) csv << (i ? "," : "") << out[0].histogram[i];
  csv << "\n";
  return csv ? 0 : 1;
}
