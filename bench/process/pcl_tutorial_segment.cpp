// The baseline of bench/process.sh: the segmentation of PCL's "Euclidean Cluster Extraction"
// tutorial as the program a PCL user would write, timed as a whole process like ccvfh-segment.
// Its steps and parameters follow the tutorial (tutorial_steps.hpp), each cluster written as a PCD. The points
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

#include <pcl/io/pcd_io.h>

#include "tutorial_steps.hpp"

using tutorial::Cloud;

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

  Cloud::Ptr filtered;
  const std::vector<pcl::PointIndices> clusters = tutorial::clusters(cloud, leaf, filtered);

  std::filesystem::create_directories(argv[2]);
  pcl::PCDWriter writer;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    Cloud object(*filtered, clusters[k].indices);
    writer.writeBinary(std::string(argv[2]) + "/cluster_" + std::to_string(k + 1) + ".pcd", object);
  }
  std::printf("%zu clusters\n", clusters.size());
  return 0;
}
