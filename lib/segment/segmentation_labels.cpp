// readSegmentationLabels (overlay.hpp): apart from the drawing, so that a tool reading a
// segmentation back does not link OpenCV's imgproc through overlay.cpp.
#include <string>

#include "io/cloud_io.hpp"
#include "io/input_error.hpp"
#include "segment/overlay.hpp"

namespace ccvfh::segment {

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
