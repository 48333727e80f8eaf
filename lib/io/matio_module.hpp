#pragma once
// libmatio drags in HDF5 and, through it, libcurl, OpenSSL, Kerberos and LDAP: 36 libraries that
// ccvfh-eval and ccvfh-dataset mapped at every start (about 10 ms) only because two of their
// commands read Washington Scenes .mat labels. The reader is therefore the module
// libccvfh_io_matio.so, loaded when a .mat file is first read (io/optional_module.hpp).
#include <cstddef>
#include <filesystem>

#include "io/scene_box_labels.hpp"

namespace ccvfh::io {

struct MatioModule {
  std::size_t labels_size = 0, box_size = 0;  // checked before calling: no module of another build
  SceneBoxLabels (*read_scene_box_labels)(const std::filesystem::path& mat) = nullptr;
};

inline constexpr const char* kMatioModule = "libccvfh_io_matio.so";
inline constexpr const char* kMatioEntry = "ccvfh_io_matio_module";

// The module's functions, loaded on the first call; throws InputError when it cannot be.
const MatioModule& matioModule();

// In the module (scene_box_labels_matio.cpp): what readSceneBoxLabels does.
SceneBoxLabels readSceneBoxLabelsWithMatio(const std::filesystem::path& mat);

}  // namespace ccvfh::io
