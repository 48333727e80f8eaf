#pragma once
// Outputs are never half-written: everything goes to a temporary file in the same folder,
// which is renamed over the final name only once it is complete (rename(2) is atomic within a
// file system). A killed tool leaves at worst a stray ".<name>.tmp.<pid>.<n>" file. Files are
// not fsync'ed: the guarantee is against a killed process, not against a power cut.
#include <filesystem>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

namespace ccvfh::io {

// Writes `content` to `path` atomically. Throws InputError when the folder cannot be written.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

// Writes files that belong together (a CSV and its sidecar): every temporary file is complete
// before the first rename, so a full disk leaves the previous pair, or none, never a mix. The
// renames happen in the given order. The contents are views: the caller keeps them alive.
void writeFilesAtomic(const std::vector<std::pair<std::filesystem::path, std::string_view>>& files);

// Calls `write(tmp)` with a temporary path next to `path`, then renames it to `path`.
// For writers that only take a file name (PCL, OpenCV). If `write` throws or the result is
// empty/missing, the temporary file is removed and the final name is left untouched.
void writeAtomicVia(const std::filesystem::path& path,
                    const std::function<void(const std::filesystem::path& tmp)>& write);

// Creates `dir` (and parents) or throws InputError naming it.
void ensureDirectory(const std::filesystem::path& dir);

}  // namespace ccvfh::io
