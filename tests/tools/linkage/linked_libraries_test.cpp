// What each tool makes the dynamic loader map at start-up (docs/conventions.md, "Start-up"). A
// tool that links Debian's OpenCV imgcodecs gets GDAL and some 140 more libraries, and a quarter
// of a second of start-up with them; the bounds keep such a dependency from coming back unseen.
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ccvfh {
namespace {

std::string lddOf(const std::string& tool) {
  const std::string cmd = "ldd " + test::shellQuote(std::string(CCVFH_TOOL_DIR) + "/" + tool) + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[4096];
  while (pipe && fgets(buf, sizeof buf, pipe.get())) out += buf;
  return out;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

struct Bound {
  const char* tool;
  int max_libraries;  // measured count (commit of this test) plus a margin of about 20 %
};

class LinkedLibraries : public ::testing::TestWithParam<Bound> {};

TEST_P(LinkedLibraries, NoGdalAndNoMoreLibrariesThanTheBound) {
#if defined(__SANITIZE_ADDRESS__)
  // Debian's GCC passes --as-needed to the linker only without -fsanitize (`gcc -dumpspecs`:
  // %{!fsanitize=*:--as-needed}), so a sanitizer build keeps every PCL, VTK and Qt library that the
  // link line names (160 and more). The bounds are for the release build that users run.
  GTEST_SKIP() << "sanitizer build: Debian's GCC links without --as-needed under -fsanitize; the bounds are for release builds";
#endif
  const Bound b = GetParam();
  const std::string ldd = lddOf(b.tool);
  ASSERT_NE(ldd.find("libc.so"), std::string::npos) << ldd;  // ldd did run on a dynamic executable
  EXPECT_EQ(ldd.find("libgdal"), std::string::npos) << b.tool << " links GDAL (through OpenCV imgcodecs?)\n" << ldd;
  EXPECT_EQ(ldd.find("libopencv_imgcodecs"), std::string::npos) << b.tool << "\n" << ldd;
  // PCL is only in the modules that the stock-PCL methods load on first use (io/optional_module.hpp).
  EXPECT_EQ(ldd.find("libpcl_"), std::string::npos) << b.tool << " links PCL\n" << ldd;
  // libmatio (and HDF5, libcurl, OpenSSL behind it) only in the .mat reader's module.
  EXPECT_EQ(ldd.find("libmatio"), std::string::npos) << b.tool << " links libmatio\n" << ldd;
  EXPECT_EQ(ldd.find("libhdf5"), std::string::npos) << b.tool << " links HDF5\n" << ldd;
  // ccvfh-segment draws its overlays through a module (segment/overlay_module.hpp), ccvfh-describe
  // its plots (describe/plot_module.hpp); neither needs OpenCV for anything else.
  if (b.tool == std::string("ccvfh-segment") || b.tool == std::string("ccvfh-describe")) {
    EXPECT_EQ(ldd.find("libopencv_"), std::string::npos) << b.tool << " links OpenCV\n" << ldd;
  }
  // ccvfh-eval's drawing is a module too (evaluate/draw_module.hpp), and so is the parse of a model
  // without its cache (learn/model_reader_module.hpp): classify needs no OpenCV.
  if (b.tool == std::string("ccvfh-eval")) {
    EXPECT_EQ(ldd.find("libopencv_"), std::string::npos) << b.tool << " links OpenCV\n" << ldd;
  }
  // libstdc++ is linked into every tool but ccvfh-train, which links OpenCV (CMakeLists.txt,
  // ccvfh_tool): loading libstdc++.so had been 1.0-1.8 ms of a tool's start (docs/conventions.md).
#if defined(__GNUC__) && !defined(__clang__)
  if (b.tool != std::string("ccvfh-train")) {
    EXPECT_EQ(ldd.find("libstdc++"), std::string::npos) << b.tool << " loads libstdc++.so\n" << ldd;
  }
#endif
  EXPECT_LE(lines(ldd), b.max_libraries) << b.tool << "\n" << ldd;
}

INSTANTIATE_TEST_SUITE_P(Tools, LinkedLibraries,
                         ::testing::Values(Bound{"ccvfh-segment", 16}, Bound{"ccvfh-describe", 16},
                                           Bound{"ccvfh-train", 30}, Bound{"ccvfh-eval", 15},
                                           Bound{"ccvfh-grasp", 12}, Bound{"ccvfh-synth", 15},
                                           Bound{"ccvfh-dataset", 15}),
                         [](const auto& info) {
                           std::string n = info.param.tool;
                           for (auto& c : n) if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace ccvfh
