// The one exported function of libccvfh_segment_overlay.so (overlay_module.hpp says why it exists).
#include "segment/overlay.hpp"
#include "segment/overlay_module.hpp"

extern "C" __attribute__((visibility("default"))) const ccvfh::segment::OverlayModule*
ccvfh_segment_overlay_module() {
  using namespace ccvfh::segment;
  static const OverlayModule m{sizeof(ccvfh::io::Cloud), sizeof(Segmentation), &writeOverlay};
  return &m;
}
