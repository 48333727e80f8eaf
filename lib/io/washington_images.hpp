#pragma once
// The Washington RGB-D Object Dataset (Lai et al. 2011) in its two image releases, read as the
// object's cloud, the same one from either (docs/datasets.md, "The Washington image releases"):
//  - cropped: <frame>_crop.png (colour), <frame>_depthcrop.png (16-bit depth), <frame>_maskcrop.png
//    (the object's pixels) and <frame>_loc.txt (where the crop's corner lies in the frame);
//  - full: <frame>.png, <frame>_depth.png and <frame>_mask.png (its <frame>_loc.txt is not needed).
#include <cstdint>
#include <filesystem>

#include "io/camera_intrinsics.hpp"
#include "io/cloud_io.hpp"
#include "io/washington_frame_files.hpp"

namespace ccvfh::io {

// The crop's top-left corner in the frame, 0-based. The file holds one line "x,y" counting from
// 1 (the dataset was made in MATLAB): pixel (u, v) of the crop is pixel (u + x - 1, v + y - 1) of
// the frame. Throws InputError for anything else.
struct CropCorner {
  std::uint32_t x = 0, y = 0;
};
CropCorner readCropLocation(const std::filesystem::path& path);

// The object's cloud: one point per mask pixel with a depth, in frame row order (but the mask's
// leaks onto the background behind the object: objectDepthRange in the .cpp), back-projected
// with the frame's pixel coordinates (so a crop and its full frame give the same points, bit for
// bit); unorganised (height 1), with those pixel coordinates as the point-cloud release's imX/imY.
// A crop's frame is camera.width x camera.height, or 640 x 480 when the camera gives no size.
// Throws InputError (one line naming the file) for a missing depth, mask or location file, images
// of different sizes, a crop outside the frame, an empty mask, or no depth under the mask.
LoadedCloud loadWashingtonImages(const std::filesystem::path& colour, WashingtonImageForm form,
                                 const CameraIntrinsics& camera);

}  // namespace ccvfh::io
