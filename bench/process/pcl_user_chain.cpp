// The baseline of bench/process.sh's whole chain: one real RGB-D frame recognised as a PCL user
// would write it from the tutorials, in one program: the frame read with libpng (through ccvfh's
// thin io/png_codec, as OpenCV's imgcodecs would bring GDAL along) and back-projected (Kinect v1:
// f = 570.3, centre (320, 240), depth in mm), the tutorial segmentation
// (tutorial_steps.hpp, 1 cm voxel grid), stock CVFH per cluster, and the same SVM as ccvfh's: the
// opencv_ml_svm node and the standardisation of a CVFH model.yml written by ccvfh-train, read with
// cv::FileStorage. Prints one line per cluster: its centroid (the paper's grasp point) and class.
// LEAF as in pcl_tutorial_segment: 0 runs the same steps on the full-resolution frame.
//   pcl_user_chain COLOUR.png DEPTH.png CVFH_MODEL.yml [LEAF]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "io/png_codec.hpp"
#include "tutorial_steps.hpp"

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: pcl_user_chain COLOUR.png DEPTH.png CVFH_MODEL.yml [LEAF]\n");
    return 2;
  }
  float leaf = 0.01f;
  if (argc == 5) {
    char* end = nullptr;
    leaf = std::strtof(argv[4], &end);
    if (end == argv[4] || *end != '\0' || !(leaf >= 0)) {
      std::fprintf(stderr, "pcl_user_chain: LEAF '%s' is not a size in metres (0 for no voxel grid)\n", argv[4]);
      return 2;
    }
  }
  ccvfh::io::RasterImage colour, depth;
  try {
    colour = ccvfh::io::readPng(argv[1], ccvfh::io::PngTarget::kRgb8);
    depth = ccvfh::io::readPng(argv[2], ccvfh::io::PngTarget::kDepth16);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcl_user_chain: %s\n", e.what());
    return 2;
  }
  if (colour.width != depth.width || colour.height != depth.height) {
    std::fprintf(stderr, "pcl_user_chain: %s and %s differ in size\n", argv[1], argv[2]);
    return 2;
  }
  const int w = static_cast<int>(depth.width), h = static_cast<int>(depth.height);
  tutorial::Cloud::Ptr cloud(new tutorial::Cloud(w, h));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      pcl::PointXYZRGB& p = cloud->at(u, v);
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float z = depth.words[i] / 1000.f;
      p.r = colour.bytes[3 * i], p.g = colour.bytes[3 * i + 1], p.b = colour.bytes[3 * i + 2];
      if (z == 0) {
        p.x = p.y = p.z = NAN;
        continue;
      }
      p.x = (u - 320.f) * z / 570.3f, p.y = (v - 240.f) * z / 570.3f, p.z = z;
    }
  cloud->is_dense = false;

  cv::FileStorage model(argv[3], cv::FileStorage::READ);
  const cv::Ptr<cv::ml::SVM> svm = cv::Algorithm::read<cv::ml::SVM>(model["opencv_ml_svm"]);
  std::vector<double> mean, scale;
  model["ccvfh"]["scaling"]["mean"] >> mean;
  model["ccvfh"]["scaling"]["scale"] >> scale;
  std::vector<std::string> classes;
  model["ccvfh"]["classes"] >> classes;
  if (!svm || mean.size() != 308 || scale.size() != 308) {
    std::fprintf(stderr, "pcl_user_chain: %s is not a CVFH model of ccvfh-train\n", argv[3]);
    return 2;
  }

  tutorial::Cloud::Ptr filtered;
  for (const auto& cluster : tutorial::clusters(cloud, leaf, filtered)) {
    pcl::PointCloud<pcl::PointXYZ> object;
    double cx = 0, cy = 0, cz = 0;
    for (int i : cluster.indices) {
      const auto& p = (*filtered)[i];
      object.push_back({p.x, p.y, p.z});
      cx += p.x, cy += p.y, cz += p.z;
    }
    const double n = static_cast<double>(cluster.indices.size());
    const auto signature = tutorial::stockCvfh(object);
    std::string name = "-";
    if (!signature.empty()) {
      cv::Mat row(1, 308, CV_32F);
      for (int i = 0; i < 308; ++i) row.at<float>(i) = static_cast<float>((signature[0].histogram[i] - mean[i]) * scale[i]);
      const int k = static_cast<int>(std::lround(svm->predict(row)));
      name = k >= 0 && k < static_cast<int>(classes.size()) ? classes[k] : "?";
    }
    std::printf("%.4f %.4f %.4f %s\n", cx / n, cy / n, cz / n, name.c_str());
  }
  return 0;
}
