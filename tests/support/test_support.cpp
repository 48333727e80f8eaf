#include "support/test_support.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace ccvfh::test {
namespace fs = std::filesystem;

namespace {
// The per-process parents of the scratch folders and of runTool's captures. They are removed when
// the test program ends, but only if empty: a failed test's scratch folder is kept for reading.
class ProcessTempDirs {
 public:
  ~ProcessTempDirs() {
    std::error_code ec;
    for (const char* prefix : {"ccvfh-test-", "ccvfh-run-"})
      fs::remove(fs::temp_directory_path(ec) / (prefix + std::to_string(::getpid())), ec);
  }
};
const ProcessTempDirs process_temp_dirs;
}  // namespace

ScratchDir::ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name)
    if (c == '/') c = '_';
  path_ = fs::temp_directory_path() / ("ccvfh-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info && info->result() && info->result()->Failed()) return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::binary);
  out << content;
}

CommandResult runTool(const std::string& tool, const std::string& args) {
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path() / ("ccvfh-run-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / ("out" + std::to_string(counter));
  const fs::path err = dir / ("err" + std::to_string(counter++));
  const std::string cmd = shellQuote(std::string(CCVFH_TOOL_DIR) + "/" + tool) + " " + args + " </dev/null >" +
                          shellQuote(out.string()) + " 2>" + shellQuote(err.string());
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = readText(out);
  r.err = readText(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return r;
}

fs::path realData(const std::string& relative) {
  const char* env = std::getenv("CCVFH_SHARED_REAL_DIR");
  const fs::path base = env ? fs::path(env) : fs::path(CCVFH_SHARED_REAL_DIR);
  const fs::path p = base / relative;
  std::error_code ec;
  return fs::exists(p, ec) ? p : fs::path();
}

}  // namespace ccvfh::test
