// Rows of docs/robustness.md that cut across tools: odd but legal clouds, outputs that cannot
// be written, and a tool killed while writing. Each tool's own tests cover its specific inputs.
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/cloud_io.hpp"
#include "io/feature_table.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

// Lines that report an error (info and progress lines are logs, not error reports).
int errorLines(const std::string& s) {
  int n = 0;
  for (std::size_t at = s.find("error:"); at != std::string::npos; at = s.find("error:", at + 1)) ++n;
  return n;
}

void writeCloud(const fs::path& p, int n, bool one_colour) {
  io::Cloud c;
  for (int i = 0; i < n; ++i) {
    pcl::PointXYZRGB q;
    q.x = 0.004f * (i % 20);
    q.y = 0.004f * (i / 20);
    q.z = 0.8f + 0.0005f * static_cast<float>((i * 7) % 13);
    q.r = one_colour ? 90 : static_cast<std::uint8_t>(i * 37);
    q.g = one_colour ? 90 : static_cast<std::uint8_t>(i * 11);
    q.b = one_colour ? 90 : static_cast<std::uint8_t>(i * 5);
    c.push_back(q);
  }
  io::saveCloud(p, c);
}

TEST(Robustness, OnePointAndOneColourCloudsGiveNoNanAndNoCrash) {
  ScratchDir dir;
  writeCloud(dir / "one.pcd", 1, false);
  writeCloud(dir / "grey.pcd", 400, true);
  const auto r = test::runTool("ccvfh-describe", shellQuote((dir / "one.pcd").string()) + " " +
                                                     shellQuote((dir / "grey.pcd").string()) + " --output " +
                                                     shellQuote((dir / "f.csv").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;  // the one-point cloud is skipped with a reason, the grey one described
  const auto t = io::readFeatureTable(dir / "f.csv");  // the reader refuses NaN
  EXPECT_EQ(t.rows(), 1u);
  EXPECT_NE(r.err.find("one.pcd"), std::string::npos) << r.err;
  const auto strict = test::runTool("ccvfh-describe", shellQuote((dir / "one.pcd").string()) + " --strict --output " +
                                                          shellQuote((dir / "g.csv").string()));
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "g.csv"));
}

TEST(Robustness, UnwritableOutputIsExit2WithOneLineNamingIt) {
  ScratchDir dir;
  writeCloud(dir / "c.pcd", 400, false);
  test::writeText(dir / "file", "x");  // "file/..." cannot be created, even by root
  const std::string bad = shellQuote((dir / "file" / "out").string());
  const std::string cloud = shellQuote((dir / "c.pcd").string());
  const std::pair<const char*, std::string> runs[] = {
      {"ccvfh-describe", cloud + " --output " + bad + ".csv"},
      {"ccvfh-segment", cloud + " --output " + bad},
      {"ccvfh-synth", "objects --frames-per-video 1 --instances 1 --output " + bad},
      {"ccvfh-grasp", "--print-robot ur5 --output " + bad + ".json"},
  };
  for (const auto& [tool, args] : runs) {
    const auto r = test::runTool(tool, args);
    EXPECT_EQ(r.exit_code, 2) << tool << ": " << r.err;
    EXPECT_EQ(errorLines(r.err), 1) << tool << ": " << r.err;
    EXPECT_NE(r.err.find("file/out"), std::string::npos) << tool << ": " << r.err;
  }
}

// A tool killed at any moment leaves no partial file under a final name: every .pcd present
// afterwards reads completely (half-written ones could only exist under temporary names).
TEST(Robustness, KilledWriterLeavesOnlyCompleteFiles) {
  ScratchDir dir;
  const std::string cmd = shellQuote(std::string(CCVFH_TOOL_DIR) + "/ccvfh-synth") + " objects --small --jobs 1 --output " +
                          shellQuote((dir / "set").string()) + " -q >/dev/null 2>&1 & pid=$!; sleep 1; kill -9 $pid; wait $pid";
  std::system(("bash -c " + shellQuote(cmd)).c_str());
  int complete = 0;
  if (!fs::exists(dir / "set")) return;  // killed before it wrote anything: nothing to check
  for (const auto& e : fs::recursive_directory_iterator(dir / "set")) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || e.path().extension() != ".pcd" || name[0] == '.') continue;
    EXPECT_NO_THROW(io::loadCloud(e.path())) << e.path();
    ++complete;
  }
  RecordProperty("complete_files", complete);
}

}  // namespace
}  // namespace ccvfh

namespace ccvfh {
namespace {

test::CommandResult classifyWith(const std::string& model_file, const test::ScratchDir& dir) {
  test::writeText(dir / "f.csv", "id,label,t_000,t_001\na,x,0,1\n");
  return test::runTool("ccvfh-eval", "classify --model " +
                                         test::shellQuote(std::string(CCVFH_SOURCE_DIR) + "/tests/tools/robustness/data/" +
                                                          model_file) +
                                         " " + test::shellQuote((dir / "f.csv").string()) + " --output " +
                                         test::shellQuote((dir / "out").string()));
}

// A damaged model.yml on which OpenCV 4.6's YAML parser loops forever (found by fuzzing): the
// checksum refuses it before OpenCV's parser sees it.
TEST(Robustness, ModelThatHangsOpenCvsParserIsRefusedByItsChecksum) {
  test::ScratchDir dir;
  const auto r = classifyWith("opencv-yaml-hang.yml", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("content_checksum"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "predictions.csv"));
}

// The same file with its checksum forged reaches OpenCV's parser: the tool's watchdog turns the
// endless loop into one error line and exit 2 instead of a hang.
TEST(Robustness, ModelWithAForgedChecksumThatHangsOpenCvIsStoppedByTheWatchdog) {
  test::ScratchDir dir;
  const auto r = classifyWith("opencv-yaml-hang-forged-checksum.yml", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("could not be parsed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "predictions.csv"));
}

}  // namespace
}  // namespace ccvfh

namespace ccvfh {
namespace {
namespace fs = std::filesystem;

// A tiny tmpfs mounted over a scratch folder: the only way to make "disk full" happen for real.
// Needs root (CAP_SYS_ADMIN); elsewhere the test skips and says so.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, const char* size) : dir_(dir) {
    fs::create_directories(dir_);
    mounted_ = std::system(("mount -t tmpfs -o size=" + std::string(size) + " tmpfs " + test::shellQuote(dir_.string()) +
                            " 2>/dev/null")
                               .c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) std::system(("umount -l " + test::shellQuote(dir_.string())).c_str());
  }
  bool mounted() const { return mounted_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// What a full disk must leave behind: nothing under a temporary name, and every file under a
// final name complete (a PCD that reads, JSON that parses, a CSV that ends with a newline), and
// no features sidecar without its CSV.
void expectOnlyCompleteFiles(const fs::path& root, const std::string& tool) {
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const fs::path p = e.path();
    EXPECT_NE(p.filename().string()[0], '.') << tool << " left a temporary file: " << p;
    if (p.extension() == ".pcd") {
      EXPECT_NO_THROW(io::loadCloud(p)) << tool << ": " << p;
    }
    if (p.extension() == ".json") {
      EXPECT_FALSE(nlohmann::json::parse(test::readText(p), nullptr, false).is_discarded()) << tool << ": " << p;
    }
    const std::string name = p.string();
    if (name.size() > 9 && name.substr(name.size() - 9) == ".csv.json") {
      EXPECT_TRUE(fs::exists(name.substr(0, name.size() - 5))) << tool << " left a sidecar without its CSV: " << p;
    }
    if (p.extension() == ".csv") {
      const std::string t = test::readText(p);
      EXPECT_TRUE(!t.empty() && t.back() == '\n') << tool << ": " << p;
    }
  }
}

TEST(Robustness, FullDiskIsExit2WithOneLineAndLeavesNoPartialFile) {
  test::ScratchDir dir;
  SmallDisk disk(dir / "disk", "12k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): full disk not tested";
  writeCloud(dir / "c.pcd", 400, false);
  writeCloud(dir / "d.pcd", 400, false);
  const auto scenes = test::runTool("ccvfh-synth", "scenes --count 1 --output " + test::shellQuote((dir / "scenes").string()));
  ASSERT_EQ(scenes.exit_code, 0) << scenes.err;
  const std::string set = test::shellQuote((dir / "set").string());
  const std::string features = test::shellQuote((dir / "f.csv").string());
  const std::string model = test::shellQuote((dir / "m.yml").string());
  for (const auto& [tool, args] : {std::pair<const char*, std::string>{"ccvfh-synth", "objects --frames-per-video 3 --instances 1 --output " + set},
                                   {"ccvfh-describe", set + "/rgbd-dataset --jobs 2 --output " + features},
                                   {"ccvfh-train", features + " --folds 2 --output " + model}})
    ASSERT_EQ(test::runTool(tool, args).exit_code, 0) << tool;
  const std::string out = (dir / "disk").string();
  const std::string clouds = test::shellQuote((dir / "c.pcd").string()) + " " + test::shellQuote((dir / "d.pcd").string());
  const std::pair<const char*, std::string> runs[] = {
      {"ccvfh-describe", clouds + " --output " + test::shellQuote(out + "/f.csv")},
      {"ccvfh-segment", test::shellQuote((dir / "scenes" / "scene_000.pcd").string()) + " --overlay " +
                            test::shellQuote(out + "/seg/overlay.png") + " --output " + test::shellQuote(out + "/seg")},
      {"ccvfh-synth", "objects --frames-per-video 2 --instances 1 --output " + test::shellQuote(out + "/set")},
      {"ccvfh-train", features + " --folds 2 --output " + test::shellQuote(out + "/m.yml")},
      {"ccvfh-eval", "classify --model " + model + " " + features + " --output " + test::shellQuote(out + "/eval")},
  };
  for (const auto& [tool, args] : runs) {
    const auto r = test::runTool(tool, args);
    EXPECT_EQ(r.exit_code, 2) << tool << ": " << r.err;
    EXPECT_EQ(errorLines(r.err), 1) << tool << ": " << r.err;
    EXPECT_NE(r.err.find("space"), std::string::npos) << tool << ": " << r.err;
    expectOnlyCompleteFiles(out, tool);
    EXPECT_FALSE(fs::exists(out + "/eval/metrics.json") || fs::exists(out + "/eval/predictions.csv"))
        << "ccvfh-eval wrote part of its set";
    std::system(("rm -rf " + test::shellQuote(out) + "/* " + test::shellQuote(out) + "/.[!.]*").c_str());
  }
}

}  // namespace
}  // namespace ccvfh
