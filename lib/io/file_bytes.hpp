#pragma once
// The whole content of an input file, with the one-line errors every reader shares (missing,
// a folder, unreadable, empty, absurdly large).
#include <filesystem>
#include <string>

namespace ccvfh::io {

// `kind` names what the file should be, for the messages ("PCD file", "PNG image").
std::string readFileBytes(const std::filesystem::path& path, const std::string& kind);

}  // namespace ccvfh::io
