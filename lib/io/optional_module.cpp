#include "io/optional_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "io/input_error.hpp"

namespace ccvfh::io {
namespace fs = std::filesystem;
namespace {

std::string loaderError() {
  const char* e = dlerror();
  return e ? e : "no reason given";
}

}  // namespace

void* loadModuleEntry(const std::string& file, const char* entry) {
  std::vector<std::string> candidates;
  if (const char* dir = std::getenv("CCVFH_MODULE_DIR"); dir && *dir) {
    candidates.push_back((fs::path(dir) / file).string());
  } else {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::exists(exe.parent_path() / file, ec)) candidates.push_back((exe.parent_path() / file).string());
    candidates.push_back(file);  // a bare name: run path, LD_LIBRARY_PATH, the system's folders
  }
  std::string reason;
  for (const auto& c : candidates) {
    // Never closed: the functions it holds are called until the process ends.
    if (void* handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      dlerror();
      if (void* address = dlsym(handle, entry)) return address;
      throw InputError(c, std::string("has no function ") + entry + " (" + loaderError() + ")",
                       "rebuild ccvfh: the module is from another version");
    }
    // Keep the first candidate's reason: when the module beside the tool exists but cannot be loaded
    // (a library it needs is missing), the bare name's "cannot open" would hide why.
    const std::string why = loaderError();
    if (reason.empty()) reason = why;
  }
  throw InputError(file, "cannot be loaded: " + reason,
                   "building the tools builds it into their folder; keep it beside them or set CCVFH_MODULE_DIR "
                   "to its folder");
}

}  // namespace ccvfh::io
