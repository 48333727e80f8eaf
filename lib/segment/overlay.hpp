#pragma once
// Drawing a segmentation: the frame with each object tinted and captioned (ccvfh-segment
// --overlay, ccvfh-eval overlay). Kept apart from the segmentation itself so that a tool that only
// draws does not link PCL's segmentation modules.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "io/cloud_io.hpp"
#include "segment/segmentation.hpp"

namespace ccvfh::segment {

// The frame's colours with each object tinted and numbered by id. Organised clouds map point i to
// pixel (i % width, i / width); unorganised ones are projected into a 640x480 image with the
// Kinect v1 intrinsics f = 570.3, c = (320, 240). Object k is labelled captions[k - 1] where
// given (a predicted class, say), else with its id.
// Objects k with greyed[k - 1] set are drawn in grey, caption too: what the classifier called no
// known object.
cv::Mat renderOverlay(const io::Cloud& cloud, const Segmentation& seg, const std::vector<std::string>& captions,
                      const std::vector<bool>& greyed);
cv::Mat renderOverlay(const io::Cloud& cloud, const Segmentation& seg, const std::vector<std::string>& captions = {});
void writeOverlay(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                  const std::vector<std::string>& captions, const std::vector<bool>& greyed);
void writeOverlay(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                  const std::vector<std::string>& captions = {});

// The segmentation stored in a ccvfh-segment folder, as far as drawing needs it: the objects'
// point indices from labels.pcd (id k = label k). Throws InputError when labels.pcd does not
// match `cloud`'s size.
Segmentation readSegmentationLabels(const std::filesystem::path& dir, const io::Cloud& cloud);

}  // namespace ccvfh::segment
