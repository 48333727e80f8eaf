#pragma once
// The text of model.yml / model.json that both its writer and its readers must agree on (the
// layout: docs/learn.md, "model.yml layout").
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ccvfh::learn {

inline const std::string kModelFormat = "ccvfh-model/3";
// JSON text behind a prefix: FileStorage reads a string that starts with '{' as a map opener.
inline const std::string kModelJsonPrefix = "json:";
// The checksum is FNV-1a over the file's bytes with its own 16 hex digits read as zeros, so it
// is written in place after FileStorage has produced the text.
inline const std::string kChecksumKey = "content_checksum";
inline const std::string kChecksumPrefix = "fnv1a64:";
inline const std::string kChecksumPlaceholder = "0000000000000000";

// Throws io::InputError naming `path` unless `text` carries its own valid checksum. Returns the
// FNV-1a of the whole text.
std::uint64_t checkModelChecksum(std::string_view text, const std::filesystem::path& path);

}  // namespace ccvfh::learn
