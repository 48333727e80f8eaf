// The stock-PCL methods, the .mat reader, the overlay drawing, the descriptor plot and ccvfh-eval's drawing are modules loaded on first use
// (lib/io/optional_module.hpp), so that the tools start without PCL and HDF5. The default methods must not need them, and a module that cannot be
// loaded is one line and exit 2, with nothing written.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io/cloud_io.hpp"
#include "lib/segment/synthetic_scene.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

// Each test runs in a process of its own (gtest_discover_tests), and the tools inherit this.
class WithoutModules : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_ / "no-modules");
    ::setenv("CCVFH_MODULE_DIR", (dir_ / "no-modules").c_str(), 1);
    io::saveCloud(dir_ / "scene.pcd", *test::defaultScene().cloud);
  }
  std::string path(const std::string& name) const { return shellQuote((dir_ / name).string()); }
  // `tool args` without the modules: exit 2, one line naming `module`, no `output`; then with
  // them: exit 0 and `output` written.
  void expectNeedsModule(const char* tool, const std::string& args, const char* module, const char* output) {
    const auto without = runTool(tool, args);
    EXPECT_EQ(without.exit_code, 2) << without.err;
    EXPECT_NE(without.err.find(module), std::string::npos) << without.err;
    EXPECT_EQ(std::count(without.err.begin(), without.err.end(), '\n'), 1) << without.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / output));
    ::setenv("CCVFH_MODULE_DIR", CCVFH_TOOL_DIR, 1);
    const auto with = runTool(tool, args);
    ASSERT_EQ(with.exit_code, 0) << with.err;
    EXPECT_GT(std::filesystem::file_size(dir_ / output), 1000u);
  }
  ScratchDir dir_;
};

// Reading Washington Scenes .mat labels is the matio module's (io/matio_module.hpp); without it the
// commands that read them say so in one line, and nothing is written.
TEST_F(WithoutModules, AMatLabelFileIsOneLineAndExit2AndWritesNothing) {
  ASSERT_EQ(runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments")).exit_code, 0);
  test::writeText(dir_ / "video.mat", "not read: the module is missing before the file is opened");
  const auto boxes = runTool("ccvfh-dataset", "label-boxes " + path("segments") + " --boxes " + path("video.mat") +
                                                  " --output " + path("truth.csv"));
  EXPECT_EQ(boxes.exit_code, 2) << boxes.err;
  EXPECT_NE(boxes.err.find("libccvfh_io_matio.so"), std::string::npos) << boxes.err;
  EXPECT_EQ(std::count(boxes.err.begin(), boxes.err.end(), '\n'), 1) << boxes.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "truth.csv"));
  const auto detection = runTool("ccvfh-eval", "detection --boxes " + path("video.mat") + " " + path("segments") +
                                                   " --output " + path("detection.json"));
  EXPECT_EQ(detection.exit_code, 2) << detection.err;
  EXPECT_NE(detection.err.find("libccvfh_io_matio.so"), std::string::npos) << detection.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "detection.json"));
}

TEST_F(WithoutModules, TheDefaultMethodsRun) {
  const auto seg = runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments"));
  ASSERT_EQ(seg.exit_code, 0) << seg.err;
  const auto desc = runTool("ccvfh-describe", path("segments/object_001.pcd") + " -q --output " + path("f.csv"));
  ASSERT_EQ(desc.exit_code, 0) << desc.err;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "f.csv"));
}

TEST_F(WithoutModules, AStockPclMethodIsOneLineAndExit2AndWritesNothing) {
  const auto seg = runTool("ccvfh-segment", path("scene.pcd") + " -q --method ransac-euclidean --output " + path("segments"));
  EXPECT_EQ(seg.exit_code, 2) << seg.err;
  EXPECT_NE(seg.err.find("libccvfh_segment_pcl.so"), std::string::npos) << seg.err;
  EXPECT_NE(seg.err.find("CCVFH_MODULE_DIR"), std::string::npos) << seg.err;
  EXPECT_EQ(std::count(seg.err.begin(), seg.err.end(), '\n'), 1) << seg.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "segments/segments.json"));

  ::setenv("CCVFH_MODULE_DIR", CCVFH_TOOL_DIR, 1);
  ASSERT_EQ(runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments")).exit_code, 0);
  ::setenv("CCVFH_MODULE_DIR", (dir_ / "no-modules").c_str(), 1);
  for (const char* d : {"cvfh-pcl", "our-cvfh", "gasd-color"}) {
    const auto desc = runTool("ccvfh-describe", path("segments/object_001.pcd") + " -q --descriptor " + d +
                                                    " --output " + path("f.csv"));
    EXPECT_EQ(desc.exit_code, 2) << d << ": " << desc.err;
    EXPECT_NE(desc.err.find("libccvfh_describe_pcl.so"), std::string::npos) << desc.err;
    EXPECT_EQ(std::count(desc.err.begin(), desc.err.end(), '\n'), 1) << desc.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "f.csv")) << d;
  }
}

// --overlay draws through the overlay module (segment/overlay_module.hpp): without it the batch
// stops before any scene is segmented.
TEST_F(WithoutModules, AnOverlayIsOneLineAndExit2AndWritesNothing) {
  const auto seg = runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments") + " --overlay " +
                                                path("segments/overlay.png"));
  EXPECT_EQ(seg.exit_code, 2) << seg.err;
  EXPECT_NE(seg.err.find("libccvfh_segment_overlay.so"), std::string::npos) << seg.err;
  EXPECT_EQ(std::count(seg.err.begin(), seg.err.end(), '\n'), 1) << seg.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "segments/segments.json"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "segments/overlay.png"));

  ::setenv("CCVFH_MODULE_DIR", CCVFH_TOOL_DIR, 1);
  const auto with = runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments") + " --overlay " +
                                                 path("segments/overlay.png"));
  ASSERT_EQ(with.exit_code, 0) << with.err;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "segments/overlay.png"));
}

// `ccvfh-describe plot` draws through the plot module (describe/plot_module.hpp): without it, one
// line and no PNG; with it, the PNG.
TEST_F(WithoutModules, APlotIsOneLineAndExit2AndWritesNothing) {
  ASSERT_EQ(runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments")).exit_code, 0);
  expectNeedsModule("ccvfh-describe", "plot " + path("segments/object_001.pcd") + " -q --output " + path("plot.png"),
                    "libccvfh_describe_plot.so", "plot.png");
}

// `ccvfh-eval overlay` draws through the evaluate drawing module (evaluate/draw_module.hpp), as
// does classify's confusion matrix: without it, one line and no PNG; with it, the PNG.
TEST_F(WithoutModules, AnEvalOverlayIsOneLineAndExit2AndWritesNothing) {
  ASSERT_EQ(runTool("ccvfh-segment", path("scene.pcd") + " -q --output " + path("segments")).exit_code, 0);
  test::writeText(dir_ / "predictions.csv", "id,label,predicted,score\nother.pcd#1,,cup,1\n");
  expectNeedsModule("ccvfh-eval",
                    "overlay " + path("segments") + " -q --predictions " + path("predictions.csv") + " --output " +
                        path("overlay.png"),
                    "libccvfh_evaluate_draw.so", "overlay.png");
}

TEST(OptionalModules, AreFoundBesideTheTools) {
  ::unsetenv("CCVFH_MODULE_DIR");  // set for every test program by tests/support/module_environment.cpp
  ScratchDir dir;
  io::saveCloud(dir / "scene.pcd", *test::defaultScene().cloud);
  const auto seg = runTool("ccvfh-segment", shellQuote((dir / "scene.pcd").string()) +
                                                " -q --method ransac-euclidean --output " + shellQuote((dir / "s").string()));
  ASSERT_EQ(seg.exit_code, 0) << seg.err;
  const auto desc = runTool("ccvfh-describe", shellQuote((dir / "s/object_001.pcd").string()) +
                                                  " -q --descriptor cvfh-pcl --output " + shellQuote((dir / "f.csv").string()));
  ASSERT_EQ(desc.exit_code, 0) << desc.err;
}

}  // namespace
}  // namespace ccvfh
