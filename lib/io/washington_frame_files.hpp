#pragma once
// Which files make one frame of the Washington RGB-D Object Dataset, in each of its releases:
// <frame>.pcd (point cloud); <frame>_crop.png, _depthcrop.png, _maskcrop.png, _loc.txt (cropped);
// <frame>.png, _depth.png, _mask.png, _loc.txt (full). Names only, no decoding: for the folder
// listings of ccvfh-describe and ccvfh-dataset. The images are read by washington_images.hpp.
#include <filesystem>
#include <string>
#include <vector>

namespace ccvfh::io {

// kCompanion: a crop's depth image or mask, or a full frame's mask, given where the frame's colour
// image belongs (loadWashingtonImages refuses it, naming the file to pass).
enum class WashingtonImageForm { kNone, kCrop, kFull, kCompanion };

// kCrop for a name ending in _crop.png; kFull for <frame>.png with <frame>_mask.png or
// <frame>_loc.txt beside it (a frame of the full release, even one whose mask is missing);
// kCompanion as above; kNone otherwise (then a .png is an ordinary RGB-D pair).
WashingtonImageForm washingtonImageForm(const std::filesystem::path& colour);

// The name of the frame a file belongs to, without its form's suffix: apple_1_1_7 for
// apple_1_1_7.pcd, apple_1_1_7_crop.png and apple_1_1_7.png. Empty when `file` is none of a
// frame's files that stand for it (a depth image, a mask, a location, anything else).
std::string washingtonFrameName(const std::filesystem::path& file);

// True for a file that stands for one Washington object frame: a .pcd, a crop's colour image or
// a full frame's colour image (washingtonImageForm).
bool isWashingtonObjectFrame(const std::filesystem::path& file);

// The files of the frame whose colour image (crop or full, by `form`) is `colour`, whether they
// exist or not.
struct WashingtonFrameFiles {
  std::filesystem::path colour, depth, mask, location;
};
WashingtonFrameFiles washingtonFrameFiles(const std::filesystem::path& colour, WashingtonImageForm form);

// Every file of the frame that `file` stands for and that exists (for links to a selection).
std::vector<std::filesystem::path> washingtonFrameFileList(const std::filesystem::path& file);

// True when `name` ends in `suffix` (and is longer); `stem` is then what comes before it.
bool cutSuffix(const std::string& name, const std::string& suffix, std::string& stem);

}  // namespace ccvfh::io
