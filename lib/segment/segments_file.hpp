#pragma once
// Writing a segmentation to disk: object_NNN.pcd, labels.pcd and segments.json (the layout is
// fixed by ../shared/design/pipeline.md and documented in docs/segment.md), and the overlay PNG.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "io/cloud_io.hpp"
#include "segment/segmentation.hpp"

namespace ccvfh::segment {

struct SceneInput {
  std::string path;  // as given on the command line
  const io::LoadedCloud* loaded = nullptr;
};

// The tight box of an object's pixels in an organised scene's width x height grid; all zero
// (width 0) for an unorganised scene.
struct PixelBox {
  std::uint32_t x = 0, y = 0, width = 0, height = 0;
};
PixelBox objectPixelBox(const io::Cloud& scene, const SegmentedObject& object);

// The points of one object as written to object_NNN.pcd. From an organised scene: an organised
// cloud over the object's PixelBox, the object's points at their pixels and NaN elsewhere, so
// that ccvfh-describe finds neighbours on the pixel grid as it does for Washington clouds
// (docs/describe.md). From an unorganised scene: the object's points, height 1. Input order is
// kept either way.
io::Cloud objectCloud(const io::Cloud& scene, const SegmentedObject& object);

// The whole segments.json document. `tool` is "ccvfh-segment <version>".
nlohmann::json segmentsJson(const SceneInput& input, const SegmentOptions& opt, const Segmentation& seg,
                            const std::string& tool);

// Writes object_001.pcd ..., labels.pcd and segments.json into `dir` (created if needed), each
// atomically; stale object_NNN.pcd files from an earlier run with more objects are removed.
void writeSegmentation(const std::filesystem::path& dir, const SceneInput& input, const SegmentOptions& opt,
                       const Segmentation& seg, const std::string& tool);

// The frame's colours with each object tinted and numbered by id. Organised clouds map point i to
// pixel (i % width, i / width); unorganised ones are projected into a 640x480 image with the
// Kinect v1 intrinsics f = 570.3, c = (320, 240). Object k is labelled captions[k - 1] where
// given (a predicted class, say), else with its id.
cv::Mat renderOverlay(const io::Cloud& cloud, const Segmentation& seg, const std::vector<std::string>& captions = {});
void writeOverlay(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                  const std::vector<std::string>& captions = {});

// The segmentation stored in a ccvfh-segment folder, as far as drawing needs it: the objects'
// point indices from labels.pcd (id k = label k). Throws InputError when labels.pcd does not
// match `cloud`'s size.
Segmentation readSegmentationLabels(const std::filesystem::path& dir, const io::Cloud& cloud);

}  // namespace ccvfh::segment
