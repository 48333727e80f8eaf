#pragma once
// ccvfh-segment's library: support plane(s) out, objects above the support plane in.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "io/cloud_io.hpp"
#include "segment/segment_options.hpp"

namespace ccvfh::segment {

struct PlaneModel {
  Eigen::Vector4f coefficients = Eigen::Vector4f::Zero();  // unit normal towards the camera, d > 0
  std::size_t inliers = 0;                                  // full-resolution points in its band
};

struct SegmentedObject {
  std::vector<int> indices;  // into the input cloud, ascending
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  Eigen::Vector3f bbox_min = Eigen::Vector3f::Zero(), bbox_max = Eigen::Vector3f::Zero();
  Eigen::Matrix3f principal_axes = Eigen::Matrix3f::Identity();  // rows, descending variance
  Eigen::Vector3f principal_variances = Eigen::Vector3f::Zero();
};

struct Segmentation {
  std::string method;                  // the method that actually ran (fallback is recorded)
  std::optional<PlaneModel> support;   // the support plane, when one was found
  std::vector<PlaneModel> planes;      // every plane removed (support first)
  std::vector<SegmentedObject> objects;  // id k is objects[k-1]: by size descending, then first index
  std::vector<std::string> warnings;   // for the tool to log (no plane, no object, fallback)
};

// How one scene's work is spread over threads, never what it finds: the result is the same.
struct SceneWork {
  // "organized": the normals on a thread of their own, beside the links that read them. For a
  // scene segmented while nothing else runs: beside other scenes' workers the extra threads cost
  // more than they save (150 Table II scenes with --jobs 2: 774 -> 890 ms).
  bool normals_beside_links = false;
};

// Segments `cloud` (organised or not, NaN points allowed). Throws io::InputError when the cloud
// has no finite point in the region of interest... only when it has no finite point at all;
// an empty region or a scene without plane or object is a result with a warning.
Segmentation segmentScene(const io::Cloud& cloud, const SegmentOptions& opt, const SceneWork& work = {});

// Per-point labels: 0 = not an object, k = object k; the input's width, height and order.
pcl::PointCloud<pcl::Label> labelCloud(const io::Cloud& cloud, const Segmentation& seg);

// Fills centroid, box and principal axes from `indices` (used by both methods).
void computeObjectGeometry(const io::Cloud& cloud, SegmentedObject& object);

// Orders objects by size (descending), ties by first index, and computes their geometry.
void finaliseObjects(const io::Cloud& cloud, std::vector<std::vector<int>> clusters, Segmentation& seg);

}  // namespace ccvfh::segment
