#include "io/washington_frame_files.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

bool isPresent(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

}  // namespace

bool cutSuffix(const std::string& name, const std::string& suffix, std::string& stem) {
  if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  stem = name.substr(0, name.size() - suffix.size());
  return true;
}

WashingtonImageForm washingtonImageForm(const fs::path& colour) {
  const std::string name = colour.filename().string();
  std::string frame;
  if (cutSuffix(name, "_crop.png", frame)) return WashingtonImageForm::kCrop;
  if (cutSuffix(name, "_depthcrop.png", frame) || cutSuffix(name, "_maskcrop.png", frame)) return WashingtonImageForm::kCompanion;
  const fs::path dir = colour.parent_path();
  if (cutSuffix(name, "_mask.png", frame))
    return isPresent(dir / (frame + ".png")) ? WashingtonImageForm::kCompanion : WashingtonImageForm::kNone;
  if (!cutSuffix(name, ".png", frame)) return WashingtonImageForm::kNone;
  std::string ignored;
  if (cutSuffix(frame, "_depth", ignored)) return WashingtonImageForm::kNone;
  return isPresent(dir / (frame + "_mask.png")) || isPresent(dir / (frame + "_loc.txt")) ? WashingtonImageForm::kFull
                                                                                   : WashingtonImageForm::kNone;
}

std::string washingtonFrameName(const fs::path& file) {
  const std::string name = file.filename().string();
  std::string frame;
  if (cutSuffix(name, ".pcd", frame) || cutSuffix(name, ".PCD", frame) || cutSuffix(name, "_crop.png", frame)) return frame;
  if (washingtonImageForm(file) == WashingtonImageForm::kFull && cutSuffix(name, ".png", frame)) return frame;
  return {};
}

bool isWashingtonObjectFrame(const fs::path& file) { return !washingtonFrameName(file).empty(); }

WashingtonFrameFiles washingtonFrameFiles(const fs::path& colour, WashingtonImageForm form) {
  const bool crop = form == WashingtonImageForm::kCrop;
  std::string frame;
  cutSuffix(colour.filename().string(), crop ? "_crop.png" : ".png", frame);
  const fs::path dir = colour.parent_path();
  return {colour, dir / (frame + (crop ? "_depthcrop.png" : "_depth.png")), dir / (frame + (crop ? "_maskcrop.png" : "_mask.png")),
          dir / (frame + "_loc.txt")};
}

std::vector<fs::path> washingtonFrameFileList(const fs::path& file) {
  const WashingtonImageForm form = washingtonImageForm(file);
  if (form != WashingtonImageForm::kCrop && form != WashingtonImageForm::kFull) return {file};
  const WashingtonFrameFiles f = washingtonFrameFiles(file, form);
  std::vector<fs::path> out;
  for (const auto& p : {f.colour, f.depth, f.mask, f.location})
    if (isPresent(p)) out.push_back(p);
  return out;
}

}  // namespace ccvfh::io
