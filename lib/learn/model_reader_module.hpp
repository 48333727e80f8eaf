#pragma once
// Reading model.yml's text needs OpenCV (FileStorage, and Algorithm::read<SVM> for its SVM node),
// whose libraries cost some 5 ms of every start of a tool that links them. A classify whose model
// has a sound cache (svm_model_cache.hpp) needs none of it, so the parse is built as the module
// libccvfh_learn_opencv.so and loaded on first use (io/optional_module.hpp), as the drawing is.
#include <cstddef>
#include <filesystem>
#include <string_view>

#include "learn/svm_classifier.hpp"

namespace ccvfh::learn {

struct ModelReaderModule {
  std::size_t classifier_size = 0;  // what the loader checks: a module of another build is refused
  SvmClassifier (*read)(std::string_view text, const std::filesystem::path& path) = nullptr;
};

inline constexpr const char* kModelReaderModule = "libccvfh_learn_opencv.so";
inline constexpr const char* kModelReaderEntry = "ccvfh_learn_opencv_module";

// The module's table, loaded on the first call; throws io::InputError when it cannot be.
const ModelReaderModule& modelReaderModule();

// The module's own function: the model in `text`, whose checksum has been checked; throws
// io::InputError naming `path` (or whatever OpenCV throws) when it is not a sound model.
SvmClassifier readModelText(std::string_view text, const std::filesystem::path& path);

}  // namespace ccvfh::learn
