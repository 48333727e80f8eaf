#include "describe/descriptor.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <map>
#include <utility>

#include "describe/color_histogram.hpp"
#include "describe/color_outline.hpp"
#include "describe/principal_extents.hpp"
#include "describe/stock_pcl_module.hpp"
#include "io/input_error.hpp"

namespace ccvfh::describe {
namespace {

struct DescriptorInfo {
  std::size_t dimension;
  bool color;
  bool shape;
  bool cvfh_family;  // uses the region options and a reduction
};

const std::map<std::string, DescriptorInfo>& table() {
  static const std::map<std::string, DescriptorInfo> t = {
      {"color-cvfh", {kColorHistogramSize + kCvfhSize, true, true, true}},
      {"color-cvfh-size", {kColorHistogramSize + kCvfhSize + kExtentBins, true, true, true}},
      {"color-cvfh-pcl", {kColorHistogramSize + kCvfhSize, true, true, true}},
      {"cvfh", {kCvfhSize, false, true, true}},
      {"cvfh-pcl", {kCvfhSize, false, true, true}},
      {"color-hist", {kColorHistogramSize, true, false, false}},
      {"vfh", {kCvfhSize, false, true, false}},
      {"vfh-pcl", {kCvfhSize, false, true, false}},
      {"our-cvfh", {kCvfhSize, false, true, true}},
      {"esf", {640, false, true, false}},
      {"gasd-color", {984, true, true, false}},
  };
  return t;
}

const DescriptorInfo& info(const std::string& name) {
  const auto it = table().find(name);
  if (it == table().end()) {
    std::string all;
    for (const auto& n : descriptorNames()) all += (all.empty() ? "" : ", ") + n;
    throw io::InputError("--descriptor " + name + " is unknown (choose one of: " + all + ")");
  }
  return it->second;
}

// The paper's colour histogram comes first in these.
bool startsWithColorHistogram(const std::string& d) {
  return d == "color-cvfh" || d == "color-cvfh-size" || d == "color-cvfh-pcl" || d == "color-hist";
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A float option as the double with the same shortest text (0.02f -> 0.02, not 0.0199999996).
double shortest(float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::strtod(std::string(buf, r.ptr).c_str(), nullptr);
}

void renormaliseCvfhBlocks(CvfhHistogram& h) {
  const std::size_t starts[] = {0, kAngleBins, 2 * kAngleBins, 3 * kAngleBins, 3 * kAngleBins + kShapeBins, kCvfhSize};
  for (int b = 0; b < 5; ++b) {
    double sum = 0.0;
    for (std::size_t i = starts[b]; i < starts[b + 1]; ++i) sum += h[i];
    if (sum > 0.0)
      for (std::size_t i = starts[b]; i < starts[b + 1]; ++i) h[i] = static_cast<float>(h[i] * (100.0 / sum));
  }
}

void requireShape(const Surface& s, const SurfaceNormals* normals) {
  if (s.points.size() < 3) throw UnusableCloud("has " + std::to_string(s.points.size()) + " finite points (needs >= 3)");
  if (normals) {
    for (std::size_t i = 0; i < s.points.size(); ++i)
      if (normals->finite(i)) return;
    throw UnusableCloud("no point has a surface normal (fewer than 3 neighbours within --normal-radius everywhere)");
  }
}

std::vector<float> finiteOrThrow(std::vector<float> v) {
  for (float& x : v)
    if (!std::isfinite(x)) throw UnusableCloud("the descriptor is not finite (degenerate geometry)");
  return v;
}

}  // namespace

const std::vector<std::string>& reductionNames() {
  static const std::vector<std::string> n = {"largest", "mean", "weighted-mean", "max"};
  return n;
}

const std::vector<std::string>& descriptorNames() {
  static const std::vector<std::string> n = {"color-cvfh", "color-cvfh-size", "cvfh", "color-hist", "vfh", "our-cvfh", "esf",
                                             "gasd-color", "color-cvfh-pcl", "cvfh-pcl", "vfh-pcl"};
  return n;
}

std::size_t descriptorDimension(const std::string& d) { return info(d).dimension; }
bool descriptorUsesColor(const std::string& d) { return info(d).color; }
bool descriptorIsDeterministic(const std::string& d) { return d != "esf"; }

std::vector<DescriptorPart> descriptorParts(const std::string& d) {
  const DescriptorInfo& di = info(d);
  std::vector<DescriptorPart> parts;
  std::size_t at = 0;
  if (startsWithColorHistogram(d)) {
    parts.push_back({"H", 0, kHueBins});
    parts.push_back({"S", kHueBins, kSaturationBins});
    parts.push_back({"V", kHueBins + kSaturationBins, kValueBins});
    at = kColorHistogramSize;
  }
  const std::size_t extent = d == "color-cvfh-size" ? kExtentBins : 0;
  if (di.dimension == at + kCvfhSize + extent) {
    parts.push_back({"f1", at, kAngleBins});
    parts.push_back({"f2", at + kAngleBins, kAngleBins});
    parts.push_back({"f3", at + 2 * kAngleBins, kAngleBins});
    parts.push_back({"SDC", at + 3 * kAngleBins, kShapeBins});
    parts.push_back({"viewpoint", at + 3 * kAngleBins + kShapeBins, kViewpointBins});
    if (extent > 0) parts.push_back({"extent", at + kCvfhSize, extent});
  } else if (parts.empty()) {
    parts.push_back({d, 0, di.dimension});
  }
  return parts;
}

std::optional<std::size_t> descriptorPartOffset(const std::string& whole, const std::string& part) {
  // describeCloud builds these from the same colour and shape code paths as the parts alone.
  static const std::map<std::pair<std::string, std::string>, std::size_t> offsets = {
      {{"color-cvfh", "color-hist"}, 0},
      {{"color-cvfh", "cvfh"}, kColorHistogramSize},
      {{"color-cvfh-size", "color-cvfh"}, 0},
      {{"color-cvfh-size", "color-hist"}, 0},
      {{"color-cvfh-size", "cvfh"}, kColorHistogramSize},
      {{"color-cvfh-pcl", "color-hist"}, 0},
      {{"color-cvfh-pcl", "cvfh-pcl"}, kColorHistogramSize},
  };
  const auto it = offsets.find({whole, part});
  if (it == offsets.end()) return std::nullopt;
  return it->second;
}

void DescribeOptions::check() const {
  const DescriptorInfo& di = info(descriptor);
  if (!(voxel_size >= 0.0f) || voxel_size > 1.0f) throw io::InputError("--voxel-size must be in [0, 1] metres (0 = off)");
  if (!(normal_radius > 0.0f) || normal_radius > 1.0f) throw io::InputError("--normal-radius must be in (0, 1] metres");
  if (std::find(reductionNames().begin(), reductionNames().end(), reduction) == reductionNames().end())
    throw io::InputError("--cvfh-reduction " + reduction + " is unknown (choose largest, mean, weighted-mean or max)");
  if (color_value_norm != "none" && color_value_norm != "median")
    throw io::InputError("--color-value-norm must be none or median, not \"" + color_value_norm + "\"");
  if (color_outline_trim < 0 || color_outline_trim > 50)
    throw io::InputError("--color-outline-trim must be in [0, 50] pixels (0 = off)");
  if (di.cvfh_family) cvfh.check();
}

nlohmann::json descriptorParameters(const DescribeOptions& opt) {
  const DescriptorInfo& di = info(opt.descriptor);
  nlohmann::json p = nlohmann::json::object();
  p["descriptor"] = opt.descriptor;
  if (di.color && opt.descriptor != "gasd-color") {
    p["color_histogram"] = "hsv8-opencv h90 s51 v51, each part sums to 100";
    // Only when set: the paper's descriptor keeps the parameters (and files) it always had.
    if (opt.color_outline_trim > 0) p["color_outline_trim_px"] = opt.color_outline_trim;
    if (opt.color_value_norm != "none") p["color_value_norm"] = opt.color_value_norm;
  }
  if (di.shape) {
    p["voxel_size_m"] = shortest(opt.voxel_size);
    if (opt.descriptor != "esf" && opt.descriptor != "gasd-color") {
      p["normal_radius_m"] = shortest(opt.normal_radius);
      const bool ours = !endsWith(opt.descriptor, "-pcl");
      p["normals"] = ours ? (opt.pixel_normals
                                 ? "pca, pixel-grid neighbours when the cloud has pixels (imX/imY or organised), "
                                   "else exact radius"
                                 : "pca, exact radius")
                          : "pcl::NormalEstimation radius";
      p["angle_binning"] = ours && opt.descriptor != "our-cvfh" ? "full-range" : "pcl-1.13";
    }
  }
  if (di.cvfh_family) {
    p["cvfh_reduction"] = opt.reduction;
    p["eps_angle_rad"] = shortest(opt.cvfh.eps_angle);
    p["curvature_threshold"] = shortest(opt.cvfh.curvature_threshold);
    p["cluster_tolerance_m"] = shortest(opt.cvfh.cluster_tolerance);
    p["region_normal_radius_m"] = shortest(opt.cvfh.region_normal_radius);
    p["min_region_points"] = opt.cvfh.min_region_points;
  }
  if (opt.descriptor == "color-cvfh-size") p["extent"] = "principal axes, largest first, 1-99 % rank range, metres";
  return p;
}

CvfhHistogram reduceRegions(const std::vector<CvfhHistogram>& hists, const std::vector<std::size_t>& sizes,
                            const std::string& reduction) {
  if (hists.empty()) throw std::logic_error("reduceRegions: no histogram");
  if (hists.size() == 1) return hists[0];
  CvfhHistogram out{};
  if (reduction == "largest") {
    std::size_t best = 0;
    for (std::size_t r = 1; r < hists.size(); ++r)
      if (r < sizes.size() && sizes[r] > sizes[best]) best = r;  // ties: the first region
    return hists[best];
  }
  if (reduction == "max") {
    out = hists[0];
    for (const auto& h : hists)
      for (std::size_t i = 0; i < kCvfhSize; ++i) out[i] = std::max(out[i], h[i]);
    renormaliseCvfhBlocks(out);
    return out;
  }
  const bool weighted = reduction == "weighted-mean";
  if (!weighted && reduction != "mean") throw std::logic_error("reduceRegions: unknown reduction " + reduction);
  std::array<double, kCvfhSize> acc{};
  double total = 0.0;
  for (std::size_t r = 0; r < hists.size(); ++r) {
    const double w = weighted && r < sizes.size() ? static_cast<double>(std::max<std::size_t>(sizes[r], 1)) : 1.0;
    for (std::size_t i = 0; i < kCvfhSize; ++i) acc[i] += w * hists[r][i];
    total += w;
  }
  for (std::size_t i = 0; i < kCvfhSize; ++i) out[i] = static_cast<float>(acc[i] / total);
  return out;
}

std::vector<float> describeCloud(const io::LoadedCloud& cloud, const DescribeOptions& opt) {
  const DescriptorInfo& di = info(opt.descriptor);
  const std::string& d = opt.descriptor;
  if (cloud.finite_points == 0) throw UnusableCloud("has no finite point");
  if (di.color && !cloud.has_color) throw UnusableCloud("has no colour field (rgb/rgba), which " + d + " needs");
  std::vector<float> out;
  out.reserve(di.dimension);
  if (startsWithColorHistogram(d)) {
    const io::Cloud interior = opt.color_outline_trim > 0 ? colorInterior(cloud, opt.color_outline_trim) : io::Cloud();
    const io::Cloud& colours = opt.color_outline_trim > 0 ? interior : *cloud.cloud;
    out = opt.color_value_norm == "median" ? colorHistogramValueNormalised(colours) : colorHistogram(colours);
  }
  if (d == "gasd-color") return finiteOrThrow(stockPclDescriptors().gasd_color(cloud));
  if (!di.shape) return out;

  Surface s = finiteSurface(cloud, opt.pixel_normals && opt.voxel_size <= 0.0f);
  if (opt.voxel_size > 0.0f) s = voxelDownsample(s, opt.voxel_size);
  requireShape(s, nullptr);
  if (d == "esf") return finiteOrThrow(stockPclDescriptors().esf(s));

  CvfhHistogram h{};
  if (d == "cvfh-pcl" || d == "color-cvfh-pcl") {
    std::vector<std::size_t> sizes;
    const auto hists = stockPclDescriptors().cvfh(s, opt.normal_radius, opt.cvfh, &sizes);
    if (hists.empty()) throw UnusableCloud("pcl::CVFHEstimation returned no histogram");
    h = reduceRegions(hists, sizes, opt.reduction);
  } else if (d == "vfh-pcl") {
    h = stockPclDescriptors().vfh(s, opt.normal_radius);
  } else {
    const NeighbourSearch::Mode mode = chooseMode(s, opt.pixel_normals);
    const SurfaceNormals normals = estimateNormals(s, {}, opt.normal_radius, mode);
    requireShape(s, &normals);
    if (d == "vfh") {
      h = vfhWhole(s, normals);
    } else if (d == "our-cvfh") {
      std::vector<std::size_t> sizes;
      const auto hists = stockPclDescriptors().our_cvfh(s, normals, opt.cvfh, &sizes);
      if (hists.empty()) throw UnusableCloud("pcl::OURCVFHEstimation returned no histogram");
      h = reduceRegions(hists, sizes, opt.reduction);
    } else {
      const CvfhResult r = computeCvfh(s, normals, opt.cvfh, mode);
      std::vector<CvfhHistogram> hists;
      std::vector<std::size_t> sizes;
      for (const auto& region : r.regions) {
        hists.push_back(region.histogram);
        sizes.push_back(region.points);
      }
      h = reduceRegions(hists, sizes, opt.reduction);
    }
  }
  out.insert(out.end(), h.begin(), h.end());
  if (d == "color-cvfh-size") {
    const auto e = principalExtents(s);
    out.insert(out.end(), e.begin(), e.end());
  }
  return finiteOrThrow(std::move(out));
}

}  // namespace ccvfh::describe
