#include "output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"

namespace ccvfh::tools {

void writeOutput(const std::string& output, const std::string& text) {
  if (output != "-") {
    io::writeFileAtomic(output, text);
    return;
  }
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw io::InputError("standard output", std::string("write failed: ") + std::strerror(errno ? errno : EIO),
                         "check the pipe or the file it is redirected to");
}

}  // namespace ccvfh::tools
