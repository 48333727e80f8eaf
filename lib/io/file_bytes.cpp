#include "io/file_bytes.hpp"

#include <cstdint>
#include <fstream>

#include "io/input_error.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {
// No input of this project comes near it; a larger file is a mistake (a video, a disk image).
constexpr std::uint64_t kMaxFileBytes = std::uint64_t{4} << 30;
}  // namespace

std::string readFileBytes(const fs::path& path, const std::string& kind) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "does not exist", "check the path");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a folder, not a " + kind, "pass a " + kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened", "check its permissions");
  in.seekg(0, std::ios::end);
  const std::streamoff n = in.tellg();
  if (n <= 0) throw InputError(path, "is empty", "expected a " + kind);
  if (static_cast<std::uint64_t>(n) > kMaxFileBytes) throw InputError(path, "is too large to be a " + kind, "");
  std::string bytes(static_cast<std::size_t>(n), '\0');
  in.seekg(0);
  in.read(bytes.data(), n);
  if (!in) throw InputError(path, "could not be read completely", "check the disk");
  return bytes;
}

}  // namespace ccvfh::io
