// The baseline of bench/process.sh: stock PCL CVFH of one object as the program a PCL user would
// write (pcl::io::loadPCDFile, then tutorial_steps.hpp's stock CVFH), timed as a whole process like
// ccvfh-describe. Writes
// the first region's 308 bins as one CSV row.
//   pcl_cvfh_describe OBJECT.pcd OUT.csv
#include <cmath>
#include <cstdio>
#include <fstream>

#include <pcl/io/pcd_io.h>

#include "tutorial_steps.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pcl_cvfh_describe OBJECT.pcd OUT.csv\n");
    return 2;
  }
  pcl::PointCloud<pcl::PointXYZ> raw;
  if (pcl::io::loadPCDFile(argv[1], raw) != 0) return 2;
  const pcl::PointCloud<pcl::VFHSignature308> out = tutorial::stockCvfh(raw);
  if (out.empty()) return 1;

  std::ofstream csv(argv[2]);
  for (int i = 0; i < 308; ++i) csv << (i ? "," : "") << out[0].histogram[i];
  csv << "\n";
  return csv ? 0 : 1;
}
