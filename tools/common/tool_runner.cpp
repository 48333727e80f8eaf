#include "tool_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <thread>

#include <cstdint>
#include <cstdlib>

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "io/input_error.hpp"

#ifndef CCVFH_VERSION
#define CCVFH_VERSION "0.0.0"
#endif

namespace ccvfh::tools {
namespace {
std::chrono::steady_clock::time_point g_start = std::chrono::steady_clock::now();
int g_verbosity = 0;
bool g_quiet = false;
// The huge-page part of the heap (adviseHugePageHeap), empty when none was set up.
std::uintptr_t g_huge_begin = 0, g_huge_end = 0;

// The first 64 MB of heap in 2 MB pages. A frame's buffers are touched once each, so a tool's
// time on one frame went largely to page faults, 4 kB at a time, and under a hypervisor each
// fault costs several microseconds: 2,400 of them for one 640x480 cloud alone. The heap is grown
// by that much at once (no page of it is touched, so it costs no memory until used) and the
// kernel asked for huge pages there (transparent huge pages in "madvise" mode, Debian's default).
// Only where the heap is the program break: a sanitizer's allocator is left alone.
void adviseHugePageHeap() {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  constexpr int kReserve = 64 << 20;
  mallopt(M_TOP_PAD, kReserve);
  auto* before = static_cast<char*>(sbrk(0));
  void* probe = std::malloc(1 << 20);  // more than the heap holds free at start, so that it grows
  auto* after = static_cast<char*>(sbrk(0));
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  if (probe && after > before && at < reinterpret_cast<std::uintptr_t>(after)) {  // it grew the break
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(before) + kHuge - 1) & ~(kHuge - 1);
    const auto end = reinterpret_cast<std::uintptr_t>(after) & ~(kHuge - 1);
    if (end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0)
      g_huge_begin = begin, g_huge_end = end;
  }
  std::free(probe);
  mallopt(M_TOP_PAD, 128 << 10);  // glibc's default again: later growth as before
}

}  // namespace

void setUpForOneFrame() {
  // A thread's own arena is fresh mmap'd memory, outside the heap's huge pages, so a frame decoded
  // or a cloud built on a helper thread faulted in 4 kB at a time (ccvfh-grasp with its scene
  // loaded beside the objects: 53 to 82 ms wall). Only for one frame: threads that each work
  // through frames of a batch allocate side by side, and sharing one arena made ccvfh-segment
  // --jobs 2 over 150 scenes 10 % slower (640 to 710 ms).
  mallopt(M_ARENA_MAX, 1);
  // The kernel zeroes each page of the heap where it is first written, on the thread that writes
  // it, and under this hypervisor that is slow (up to 1.5 ms per MB where the host has taken the
  // memory back). One Kinect frame's buffers (file, decoded images, cloud, normals: 18-20 MB in
  // ccvfh-segment and ccvfh-grasp, by massif) are faulted in ahead, on a thread of their own, while
  // the main thread reads and decodes the frame. MADV_POPULATE_WRITE maps the pages without
  // writing to them, so it races with nothing that malloc hands out meanwhile; on a kernel
  // without it (before 5.14) the call fails and the pages fault as before.
  constexpr std::uintptr_t kOneFrame = std::uintptr_t{24} << 20;
  const std::uintptr_t begin = g_huge_begin, end = std::min(g_huge_end, g_huge_begin + kOneFrame);
  if (end <= begin) return;
  std::thread([begin, end] { madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE); }).detach();
}

double elapsedSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - g_start).count();
}

void addCommonOptions(CLI::App& app) {
  app.set_version_flag("--version", std::string(app.get_name()) + " " CCVFH_VERSION);
  app.add_flag("-v,--verbose", g_verbosity, "More log output (repeat for debug)");
  app.add_flag("-q,--quiet", g_quiet, "Only warnings and errors on stderr");
}

int runTool(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  g_start = std::chrono::steady_clock::now();
  // A Kinect frame passes through buffers of 1 to 10 MB (file, decoded fields, cloud, normals,
  // integral image). Above glibc's default 128 kB threshold each is a fresh mmap, and the kernel
  // zeroes every page of it again: a third of ccvfh-segment's time on one mOSD frame was page
  // faults. Kept in the heap (up to glibc's 32 MB maximum), a freed buffer serves the next one.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  adviseHugePageHeap();
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", name.c_str(), e.what(), name.c_str());
    return 2;
  }
  auto logger = spdlog::stderr_color_mt(name);
  logger->set_pattern("%n: %^%l%$: %v");
  logger->set_level(g_quiet ? spdlog::level::warn
                            : g_verbosity >= 2 ? spdlog::level::trace
                            : g_verbosity == 1 ? spdlog::level::debug
                                               : spdlog::level::info);
  spdlog::set_default_logger(logger);
  try {
    return body();
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
    return 2;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", name.c_str(), e.what(), name.c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory\n", name.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s (please report this with the input that caused it)\n",
                 name.c_str(), e.what());
    return 1;
  }
}

bool quietRequested() { return g_quiet; }

}  // namespace ccvfh::tools
