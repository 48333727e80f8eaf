#pragma once
// Writes captures in the Washington RGB-D Object Dataset's cropped image release (Lai et al.
// 2011), as the real files are: <frame>_crop.png (8-bit RGB), <frame>_depthcrop.png (16-bit grey,
// millimetres, 0 = no return), <frame>_maskcrop.png (1-bit grey) and <frame>_loc.txt ("x,y" of
// the crop's corner in the 640x480 frame, counting from 1). docs/datasets.md.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ccvfh::synth {

// A window of the frame, row-major.
struct WashingtonCrop {
  int x0 = 0, y0 = 0;                // its top-left pixel in the frame, 0-based
  int width = 0, height = 0;
  std::vector<float> depth;          // optical z (m), NaN for no return
  std::vector<std::uint32_t> rgb;    // 0x00RRGGBB
  std::vector<std::uint8_t> mask;    // 1: the object's pixel
};

// Writes the four files DIR/<frame>_crop.png, ... (each atomically).
void writeWashingtonCrop(const std::filesystem::path& dir, const std::string& frame, const WashingtonCrop& crop);

}  // namespace ccvfh::synth
