#include "segment/overlay_module.hpp"

#include "io/optional_module.hpp"

namespace ccvfh::segment {

const OverlayModule& overlayModule() {
  return io::moduleTable<OverlayModule>(kOverlayModule, kOverlayEntry, [](const OverlayModule& m) {
    return m.cloud_size == sizeof(io::Cloud) && m.result_size == sizeof(Segmentation) && m.write_overlay;
  });
}

}  // namespace ccvfh::segment
