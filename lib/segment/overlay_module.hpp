#pragma once
// ccvfh-segment --overlay draws with OpenCV (overlay.cpp), which maps libopencv_core and 14 more
// libraries at every start: most of the start-up of a tool that otherwise needs none of them. The
// drawing is therefore also built as the module libccvfh_segment_overlay.so, loaded when a scene
// first asks for an overlay (io/optional_module.hpp). ccvfh-eval draws it through its own drawing
// module (evaluate/draw_module.hpp).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "segment/segmentation.hpp"

namespace ccvfh::segment {

struct OverlayModule {
  // What the loader checks before calling: a module left over from another build is refused.
  std::size_t cloud_size = 0, result_size = 0;
  void (*write_overlay)(const std::filesystem::path& png, const io::Cloud& cloud, const Segmentation& seg,
                        const std::vector<std::string>& captions) = nullptr;
};

inline constexpr const char* kOverlayModule = "libccvfh_segment_overlay.so";
inline constexpr const char* kOverlayEntry = "ccvfh_segment_overlay_module";

// The module's functions, loaded on the first call; throws io::InputError when it cannot be.
const OverlayModule& overlayModule();

}  // namespace ccvfh::segment
