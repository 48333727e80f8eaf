#include "segment/segments_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <string_view>

#include <opencv2/imgproc.hpp>

#include "io/atomic_file.hpp"
#include "io/bgr_raster.hpp"
#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/png_codec.hpp"
#include "segment/json_number.hpp"

namespace ccvfh::segment {
namespace {

nlohmann::json vec(const Eigen::Vector3f& v) {
  return {shortestDouble(v[0]), shortestDouble(v[1]), shortestDouble(v[2])};
}

nlohmann::json planeJson(const PlaneModel& p) {
  const auto& c = p.coefficients;
  return {{"coefficients",
           {shortestDouble(c[0]), shortestDouble(c[1]), shortestDouble(c[2]), shortestDouble(c[3])}},
          {"inliers", p.inliers}};
}

std::string objectFile(std::size_t id) {
  char name[32];
  std::snprintf(name, sizeof(name), "object_%03zu.pcd", id);
  return name;
}

}  // namespace

PixelBox objectPixelBox(const io::Cloud& scene, const SegmentedObject& object) {
  if (scene.height <= 1 || object.indices.empty()) return {};
  const std::uint32_t w = scene.width;
  std::uint32_t x0 = w, y0 = scene.height, x1 = 0, y1 = 0;
  for (int i : object.indices) {
    const auto u = static_cast<std::uint32_t>(i) % w, v = static_cast<std::uint32_t>(i) / w;
    x0 = std::min(x0, u); x1 = std::max(x1, u);
    y0 = std::min(y0, v); y1 = std::max(y1, v);
  }
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

io::Cloud objectCloud(const io::Cloud& scene, const SegmentedObject& object) {
  io::Cloud obj;
  const PixelBox box = objectPixelBox(scene, object);
  if (box.width == 0) {
    obj.reserve(object.indices.size());
    for (int i : object.indices) obj.push_back(scene[i]);
    obj.width = static_cast<std::uint32_t>(obj.size());
    obj.height = 1;
    obj.is_dense = true;
    return obj;
  }
  pcl::PointXYZRGB empty;
  empty.x = empty.y = empty.z = std::numeric_limits<float>::quiet_NaN();
  empty.r = empty.g = empty.b = 0;
  obj.points.assign(static_cast<std::size_t>(box.width) * box.height, empty);
  obj.width = box.width;
  obj.height = box.height;
  obj.is_dense = false;
  for (int i : object.indices) {
    const std::uint32_t u = static_cast<std::uint32_t>(i) % scene.width - box.x,
                        v = static_cast<std::uint32_t>(i) / scene.width - box.y;
    obj.points[static_cast<std::size_t>(v) * box.width + u] = scene[i];
  }
  return obj;
}

nlohmann::json segmentsJson(const SceneInput& input, const SegmentOptions& opt, const Segmentation& seg,
                            const std::string& tool) {
  const io::LoadedCloud& lc = *input.loaded;
  nlohmann::json j;
  j["tool"] = tool;
  j["input"] = {{"path", input.path},
                {"width", lc.cloud->width},
                {"height", lc.cloud->height},
                {"points", lc.cloud->size()},
                {"finite_points", lc.finite_points},
                {"format", lc.format},
                {"frame_conversion", lc.frame_conversion}};
  if (lc.format == "rgbd-pair") {
    j["input"]["depth_image"] = lc.depth_image.string();
    j["input"]["camera"] = lc.camera.toJson();
  }
  j["method"] = opt.method;
  j["method_used"] = seg.method;
  j["parameters"] = opt.toJson();
  j["plane"] = seg.support ? planeJson(*seg.support) : nlohmann::json(nullptr);
  j["planes"] = nlohmann::json::array();
  for (const auto& p : seg.planes) j["planes"].push_back(planeJson(p));
  j["objects"] = nlohmann::json::array();
  for (std::size_t k = 0; k < seg.objects.size(); ++k) {
    const SegmentedObject& o = seg.objects[k];
    nlohmann::json axes = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) axes.push_back(vec(o.principal_axes.row(r).transpose()));
    const PixelBox box = objectPixelBox(*lc.cloud, o);
    j["objects"].push_back({{"id", k + 1},
                            {"file", objectFile(k + 1)},
                            {"points", o.indices.size()},
                            {"pixel_box", box.width == 0 ? nlohmann::json(nullptr)
                                                         : nlohmann::json{box.x, box.y, box.width, box.height}},
                            {"centroid", vec(o.centroid)},
                            {"bbox_min", vec(o.bbox_min)},
                            {"bbox_max", vec(o.bbox_max)},
                            {"principal_axes", axes},
                            {"principal_variances", vec(o.principal_variances)}});
  }
  j["warnings"] = seg.warnings;
  return j;
}

void writeSegmentation(const std::filesystem::path& dir, const SceneInput& input, const SegmentOptions& opt,
                       const Segmentation& seg, const std::string& tool) {
  io::ensureDirectory(dir);
  const io::Cloud& cloud = *input.loaded->cloud;
  for (std::size_t k = 0; k < seg.objects.size(); ++k)
    io::saveCloud(dir / objectFile(k + 1), objectCloud(cloud, seg.objects[k]));
  // A previous run into the same folder may have found more objects.
  static const std::regex object_name(R"(object_(\d+)\.pcd)");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, object_name) && std::stoul(m[1]) > seg.objects.size())
      std::filesystem::remove(entry.path(), ec);
  }
  io::saveLabels(dir / "labels.pcd", labelCloud(cloud, seg));
  io::writeJsonFile(dir / "segments.json", segmentsJson(input, opt, seg, tool));
}

cv::Mat renderOverlay(const io::Cloud& cloud, const Segmentation& seg, const std::vector<std::string>& captions) {
  const bool organised = cloud.isOrganized() && cloud.height > 1;
  const int w = organised ? static_cast<int>(cloud.width) : 640;
  const int h = organised ? static_cast<int>(cloud.height) : 480;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  std::vector<int> pixel(cloud.size(), -1);
  std::vector<float> zbuf(static_cast<std::size_t>(w) * h, INFINITY);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    int u, v;
    if (organised) {
      u = static_cast<int>(i % cloud.width);
      v = static_cast<int>(i / cloud.width);
    } else {
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) || p.z <= 0) continue;
      u = static_cast<int>(std::lround(570.3 * p.x / p.z + 320.0));
      v = static_cast<int>(std::lround(570.3 * p.y / p.z + 240.0));
      if (u < 0 || v < 0 || u >= w || v >= h) continue;
      if (p.z >= zbuf[v * w + u]) continue;  // nearest point wins the pixel
      zbuf[v * w + u] = p.z;
    }
    pixel[i] = v * w + u;
    img.at<cv::Vec3b>(v, u) = cv::Vec3b(p.b, p.g, p.r);
  }
  // Distinct hues by golden-ratio steps, so neighbouring ids do not look alike.
  for (std::size_t k = 0; k < seg.objects.size(); ++k) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(static_cast<int>(std::fmod(k * 0.618034, 1.0) * 180), 255, 255));
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b tint = bgr.at<cv::Vec3b>(0, 0);
    long su = 0, sv = 0, count = 0;
    for (int i : seg.objects[k].indices) {
      if (pixel[i] < 0) continue;
      const int u = pixel[i] % w, v = pixel[i] / w;
      cv::Vec3b& c = img.at<cv::Vec3b>(v, u);
      for (int ch = 0; ch < 3; ++ch) c[ch] = static_cast<unsigned char>((c[ch] + 2 * tint[ch]) / 3);
      su += u; sv += v; ++count;
    }
    if (count == 0) continue;
    const cv::Point at(static_cast<int>(su / count) - 8, static_cast<int>(sv / count) + 8);
    const std::string text = k < captions.size() ? captions[k] : std::to_string(k + 1);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  }
  return img;
}

void writeOverlay(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                  const std::vector<std::string>& captions) {
  io::writePng(png, io::rasterFromBgr(renderOverlay(cloud, seg, captions)));
}

Segmentation readSegmentationLabels(const std::filesystem::path& dir, const io::Cloud& cloud) {
  const io::LabelImage labels = io::loadLabels(dir / "labels.pcd");
  if (labels.labels.size() != cloud.size())
    throw io::InputError(dir / "labels.pcd", "has " + std::to_string(labels.labels.size()) + " points but its scene has " +
                                                 std::to_string(cloud.size()), "re-run ccvfh-segment on that scene");
  Segmentation seg;
  for (std::size_t i = 0; i < labels.labels.size(); ++i) {
    const std::uint32_t k = labels.labels[i];
    if (k == 0) continue;
    if (k > 100000) throw io::InputError(dir / "labels.pcd", "has object label " + std::to_string(k), "re-run ccvfh-segment");
    if (k > seg.objects.size()) seg.objects.resize(k);
    seg.objects[k - 1].indices.push_back(static_cast<int>(i));
  }
  return seg;
}

}  // namespace ccvfh::segment
