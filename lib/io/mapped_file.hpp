#pragma once
// A file's bytes mapped read-only, for large inputs read once: copying a 1 MB model into a string
// had been a quarter of ccvfh-eval classify's CPU (zero-filling it, then faulting in every page of
// the copy); a private read-only mapping of the page cache costs a handful of faults.
#include <cstddef>
#include <filesystem>
#include <string_view>

namespace ccvfh::io {

class MappedFile {
 public:
  // Throws InputError naming `path` when it cannot be opened or mapped; `kind` names what it
  // should be ("model file"). An empty file maps to an empty view.
  MappedFile(const std::filesystem::path& path, const char* kind);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ccvfh::io
