#pragma once
// The stock-PCL descriptors (pcl_descriptors.cpp: the baseline of our CVFH, and OUR-CVFH, ESF and
// GASD colour, which we do not reimplement) are built as the module libccvfh_describe_pcl.so and
// loaded when a descriptor first needs them, so that ccvfh-describe with our descriptors starts
// without PCL (io/optional_module.hpp).
#include <cstddef>
#include <vector>

#include "describe/descriptor.hpp"

namespace ccvfh::describe {

namespace pcl_stock {
// pcl::NormalEstimation (radius, kd-tree, no OpenMP) + pcl::CVFHEstimation with the same
// parameters, setNormalizeBins(true); one histogram per region.
std::vector<CvfhHistogram> cvfh(const Surface& s, float normal_radius, const CvfhOptions& opt,
                                std::vector<std::size_t>* region_sizes);
CvfhHistogram vfh(const Surface& s, float normal_radius);
std::vector<CvfhHistogram> ourCvfh(const Surface& s, const SurfaceNormals& normals, const CvfhOptions& opt,
                                   std::vector<std::size_t>* region_sizes);
std::vector<float> esf(const Surface& s);
std::vector<float> gasdColor(const io::LoadedCloud& cloud);
}  // namespace pcl_stock

struct StockPclDescriptors {
  // What the loader checks before calling: a module left over from another build is refused.
  std::size_t surface_size = 0, options_size = 0, cloud_size = 0;
  decltype(&pcl_stock::cvfh) cvfh = nullptr;
  decltype(&pcl_stock::vfh) vfh = nullptr;
  decltype(&pcl_stock::ourCvfh) our_cvfh = nullptr;
  decltype(&pcl_stock::esf) esf = nullptr;
  decltype(&pcl_stock::gasdColor) gasd_color = nullptr;
};

inline constexpr const char* kStockPclDescriptorsModule = "libccvfh_describe_pcl.so";
inline constexpr const char* kStockPclDescriptorsEntry = "ccvfh_describe_pcl_module";

// The module's functions, loaded on the first call; throws io::InputError when it cannot be.
const StockPclDescriptors& stockPclDescriptors();

}  // namespace ccvfh::describe
