#pragma once
// Code that only some options need (the stock-PCL methods) is built as shared modules and loaded
// on first use: linking PCL into a tool makes every run of it map and relocate some 25 libraries
// at start-up, about 90 ms, even when the option is never given (docs/conventions.md, "Start-up").
#include <string>

#include "io/input_error.hpp"

namespace ccvfh::io {

// The address of the function `entry` in the module `file` (a file name such as
// "libccvfh_segment_pcl.so"); the loader keeps the module once opened. The module is looked for in
// $CCVFH_MODULE_DIR when that is set, otherwise beside the running executable, then on the
// executable's run path (build trees set it to their bin/) and the dynamic loader's usual path.
// Throws InputError naming the module and the loader's reason when it cannot be loaded.
void* loadModuleEntry(const std::string& file, const char* entry);

// The table of functions that the module's `entry` returns, loaded on the first call. `fits` says
// whether the module was built with this build's types: one left over from another build is
// refused, not called. A throw caches nothing, so the next call tries again and fails the same way.
// The cache is per Table type: each module has a table type of its own.
template <class Table>
const Table& moduleTable(const std::string& file, const char* entry, bool (*fits)(const Table&)) {
  static const Table* loaded = [&] {
    const auto get = reinterpret_cast<const Table* (*)()>(loadModuleEntry(file, entry));
    const Table* table = get();
    if (!table || !fits(*table))
      throw InputError(file, "is from another build of ccvfh", "rebuild the tools and the module together");
    return table;
  }();
  return *loaded;
}

}  // namespace ccvfh::io
