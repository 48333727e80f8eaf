// Fuzzes the model.yml reader (checksum, then our ccvfh node checks on top of OpenCV's FileStorage). The
// bytes go through a file because loadClassifier, like the tools, takes a path.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#include "io/input_error.hpp"
#include "learn/svm_classifier.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/ccvfh-fuzz-model-" + std::to_string(::getpid()) + ".yml";
  // Removed at exit, so that fuzzing leaves nothing behind in /tmp.
  static const int registered = std::atexit([] { std::remove(path.c_str()); });
  (void)registered;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    ccvfh::learn::loadClassifier(path);
  } catch (const ccvfh::io::InputError&) {
  }
  return 0;
}
