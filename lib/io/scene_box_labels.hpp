#pragma once
// Ground truth of the Washington RGB-D Scenes dataset v1: one MATLAB 5 file per video
// (<place>_<video>.mat) holding `bboxes`, a 1 x F cell array (cell n = frame n) of 1 x K struct
// arrays with fields category (string), instance (integer) and top, bottom, left, right (1-based
// inclusive pixel rows and columns). Read through libmatio; see ../shared/data/real/README.md.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ccvfh::io {

struct LabelledBox {
  std::string category;  // "coffee_mug", "cap", ...
  int instance = 0;      // physical object within the category
  // 0-based, inclusive pixel columns (x) and rows (y): MATLAB's 1-based indices minus one.
  int left = 0, top = 0, right = 0, bottom = 0;
};

struct SceneBoxLabels {
  std::vector<std::vector<LabelledBox>> frames;  // frames[n - 1]: the boxes of frame n (may be empty)
};

// Throws InputError (one line naming the file) for a file libmatio cannot open, one without a
// `bboxes` cell array, or cells that are not struct arrays with the fields above.
SceneBoxLabels readSceneBoxLabels(const std::filesystem::path& mat);

}  // namespace ccvfh::io
