#include "synth/washington_crop_writer.hpp"

#include <cmath>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/png_codec.hpp"

namespace ccvfh::synth {

void writeWashingtonCrop(const std::filesystem::path& dir, const std::string& frame, const WashingtonCrop& crop) {
  const std::size_t n = static_cast<std::size_t>(crop.width) * static_cast<std::size_t>(crop.height);
  if (crop.width <= 0 || crop.height <= 0 || crop.depth.size() != n || crop.rgb.size() != n || crop.mask.size() != n)
    throw std::logic_error("writeWashingtonCrop: the crop's images do not match its size");
  const auto w = static_cast<std::uint32_t>(crop.width), h = static_cast<std::uint32_t>(crop.height);
  io::RasterImage colour{w, h, 3, 8, std::vector<std::uint8_t>(3 * n), {}};
  io::RasterImage depth{w, h, 1, 16, {}, std::vector<std::uint16_t>(n, 0)};
  io::RasterImage mask{w, h, 1, 1, std::vector<std::uint8_t>(n, 0), {}};
  for (std::size_t i = 0; i < n; ++i) {
    colour.bytes[3 * i] = static_cast<std::uint8_t>(crop.rgb[i] >> 16);
    colour.bytes[3 * i + 1] = static_cast<std::uint8_t>(crop.rgb[i] >> 8);
    colour.bytes[3 * i + 2] = static_cast<std::uint8_t>(crop.rgb[i]);
    // Whole millimetres, as the Kinect reports them (and as the renderer already rounds).
    const double mm = std::isfinite(crop.depth[i]) ? std::round(static_cast<double>(crop.depth[i]) * 1000.0) : 0.0;
    depth.words[i] = mm >= 1 && mm <= 65535 ? static_cast<std::uint16_t>(mm) : 0;
    mask.bytes[i] = crop.mask[i] ? 1 : 0;
  }
  io::writePng(dir / (frame + "_crop.png"), colour);
  io::writePng(dir / (frame + "_depthcrop.png"), depth);
  io::writePng(dir / (frame + "_maskcrop.png"), mask);
  // The dataset's tools are MATLAB's: its location counts pixels from 1.
  io::writeFileAtomic(dir / (frame + "_loc.txt"), std::to_string(crop.x0 + 1) + "," + std::to_string(crop.y0 + 1) + "\n");
}

}  // namespace ccvfh::synth
