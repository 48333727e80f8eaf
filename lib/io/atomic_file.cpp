#include "io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <unistd.h>

#include "io/input_error.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;

namespace {

fs::path temporaryNameFor(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  // Keep the extension last: PCL and OpenCV choose the format from it.
  std::string stem = path.stem().string();
  std::string name = "." + stem + ".tmp." + std::to_string(::getpid()) + "." +
                     std::to_string(counter.fetch_add(1)) + path.extension().string();
  return path.parent_path() / name;
}

void renameInto(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path, "cannot be written: " + ec.message(),
                     "check that the output folder is writable");
  }
}

}  // namespace

void ensureDirectory(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir, "cannot create output folder" + (ec ? ": " + ec.message() : std::string()),
                     "choose a writable --output location");
}

namespace {

// The temporary half of writeFileAtomic: returns the temporary file, complete, or throws.
fs::path writeTemporary(const fs::path& path, std::string_view content) {
  const fs::path tmp = temporaryNameFor(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f)
    throw InputError(path, std::string("cannot be written: ") + std::strerror(errno),
                     "check that the output folder exists and is writable");
  const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  // No fsync: rename() already guarantees that a killed tool never leaves a partial file under
  // the final name, and a sync per file made writing a 5,040-cloud dataset take minutes.
  const bool flushed = std::fflush(f) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !flushed || !closed) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError(path, std::string("write failed: ") + std::strerror(saved_errno),
                     "check free disk space");
  }
  return tmp;
}

}  // namespace

void writeFileAtomic(const fs::path& path, std::string_view content) {
  renameInto(writeTemporary(path, content), path);
}

void writeFilesAtomic(const std::vector<std::pair<fs::path, std::string_view>>& files) {
  std::vector<fs::path> tmps;
  try {
    for (const auto& [path, content] : files) tmps.push_back(writeTemporary(path, content));
  } catch (...) {
    std::error_code ec;
    for (const fs::path& t : tmps) fs::remove(t, ec);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) renameInto(tmps[i], files[i].first);
}

void writeAtomicVia(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  const fs::path tmp = temporaryNameFor(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  if (!fs::exists(tmp, ec) || fs::file_size(tmp, ec) == 0) {
    fs::remove(tmp, ec);
    throw InputError(path, "cannot be written", "check that the output folder is writable and the disk is not full");
  }
  renameInto(tmp, path);
}

}  // namespace ccvfh::io
