#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace ccvfh::io {

// Reads a JSON file; a missing file or a syntax error is an InputError naming the file.
nlohmann::json readJsonFile(const std::filesystem::path& path);

// The text of every JSON file the tools write: pretty-printed (2 spaces, trailing newline).
// Keys keep nlohmann's sorted order so that outputs are byte-identical run to run.
std::string jsonText(const nlohmann::json& j);

// Writes jsonText(j) atomically.
void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& j);

// Typed access with an InputError that names the file and the key path on a missing key or a
// wrong type, e.g. requireKey<double>(j, "camera_to_base/translation", file).
template <typename T>
T requireKey(const nlohmann::json& j, const char* key, const std::filesystem::path& file);

}  // namespace ccvfh::io

#include "io/json_file_impl.hpp"
