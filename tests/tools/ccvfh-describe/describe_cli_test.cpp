// ccvfh-describe end to end on generated clouds: outputs, determinism over --jobs, bad input.
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/cloud_io.hpp"
#include "io/feature_table.hpp"
#include "support/test_support.hpp"

namespace ccvfh {
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::shellQuote;

// A coloured half-cylinder of radius r: different radii and colours make different objects.
io::Cloud halfCylinder(float r, std::uint8_t red, std::uint64_t seed) {
  io::Cloud c;
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.0005f);
  for (float t = -1.4f; t < 1.4f; t += 0.004f / r)
    for (float h = 0; h < 0.12f; h += 0.004f) {
      pcl::PointXYZRGB p;
      p.x = r * std::sin(t) + noise(rng);
      p.y = -0.06f + h + noise(rng);
      p.z = 0.8f - r * std::cos(t) + noise(rng);
      p.r = red; p.g = 80; p.b = 40;
      c.push_back(p);
    }
  return c;
}

fs::path makeDataset(const test::ScratchDir& dir) {
  const fs::path root = dir / "rgbd-dataset";
  std::uint64_t seed = 1;
  for (const char* cat : {"apple", "cereal_box"})
    for (const char* inst : {"x_1", "x_2"}) {
      fs::create_directories(root / cat / inst);
      for (int k = 1; k <= 3; ++k)
        io::saveCloud(root / cat / inst / (std::string(cat) + inst + "_1_" + std::to_string(k) + ".pcd"),
                      halfCylinder(cat[0] == 'a' ? 0.04f : 0.08f, cat[0] == 'a' ? 200 : 60, seed++));
    }
  return root;
}

TEST(DescribeCli, WashingtonLayoutIsDeterministicOverJobs) {
  test::ScratchDir dir;
  const fs::path root = makeDataset(dir);
  const auto a = dir / "a.csv", b = dir / "b.csv";
  auto r1 = runTool("ccvfh-describe", shellQuote(root.string()) + " --output " + shellQuote(a.string()) + " --jobs 1 -q");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  auto r2 = runTool("ccvfh-describe", shellQuote(root.string()) + " --output " + shellQuote(b.string()) + " --jobs 2 -q");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(test::readText(a), test::readText(b));
  EXPECT_EQ(test::readText(a.string() + ".json"), test::readText(b.string() + ".json"));
  const io::FeatureTable t = io::readFeatureTable(a);
  ASSERT_EQ(t.rows(), 12u);
  EXPECT_EQ(t.descriptor, "color-cvfh");
  EXPECT_EQ(t.dimension, 500u);
  EXPECT_EQ(t.labels.front(), "apple");
  EXPECT_EQ(t.labels.back(), "cereal_box");
  EXPECT_EQ(t.parameters.at("cvfh_reduction"), "weighted-mean");
}

TEST(DescribeCli, OutputDashWritesTheSameCsvToStdoutAndNoSidecar) {
  test::ScratchDir dir;
  const fs::path root = makeDataset(dir);
  const auto file = dir / "f.csv";
  auto to_file = runTool("ccvfh-describe", shellQuote(root.string()) + " --output " + shellQuote(file.string()) + " -q");
  ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
  auto to_stdout = runTool("ccvfh-describe", shellQuote(root.string()) + " --output - --jobs 2");
  ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, test::readText(file));  // logs went to stderr only
  EXPECT_FALSE(fs::exists("-.json"));
  EXPECT_FALSE(fs::exists("-"));
}

TEST(DescribeCli, OtherDescriptorsLabelsAndStockPcl) {
  test::ScratchDir dir;
  io::saveCloud(dir / "one.pcd", halfCylinder(0.05f, 120, 7));
  for (const char* d : {"cvfh --cvfh-impl pcl", "color-hist", "vfh", "gasd-color", "cvfh --cvfh-reduction largest"}) {
    const auto out = dir / "f.csv";
    auto r = runTool("ccvfh-describe", shellQuote((dir / "one.pcd").string()) + " --label mug --output " +
                                           shellQuote(out.string()) + " -q --descriptor " + d);
    ASSERT_EQ(r.exit_code, 0) << d << ": " << r.err;
    const io::FeatureTable t = io::readFeatureTable(out);
    ASSERT_EQ(t.rows(), 1u) << d;
    EXPECT_EQ(t.labels[0], "mug");
  }
  EXPECT_EQ(io::readFeatureTable(dir / "f.csv").descriptor, "cvfh");
}

TEST(DescribeCli, BadInputExitsTwoWithOneLine) {
  test::ScratchDir dir;
  test::writeText(dir / "garbage.pcd", "not a point cloud\n");
  auto r = runTool("ccvfh-describe", shellQuote((dir / "garbage.pcd").string()) + " --output " +
                                         shellQuote((dir / "f.csv").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("garbage.pcd"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "f.csv"));
  r = runTool("ccvfh-describe", shellQuote((dir / "missing").string()) + " --output " + shellQuote((dir / "f.csv").string()));
  EXPECT_EQ(r.exit_code, 2);
  r = runTool("ccvfh-describe", shellQuote((dir / "garbage.pcd").string()) + " --output x.csv --descriptor sift");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--descriptor"), std::string::npos) << r.err;
}

TEST(DescribeCli, UnusableCloudIsSkippedOrStrict) {
  test::ScratchDir dir;
  io::saveCloud(dir / "a_good.pcd", halfCylinder(0.05f, 120, 7));
  io::Cloud tiny;
  tiny.push_back(halfCylinder(0.05f, 120, 7)[0]);
  io::saveCloud(dir / "b_tiny.pcd", tiny);
  const std::string args = shellQuote(dir.path().string()) + " --output " + shellQuote((dir / "f.csv").string());
  auto r = runTool("ccvfh-describe", args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("skipped"), std::string::npos);
  EXPECT_EQ(io::readFeatureTable(dir / "f.csv").rows(), 1u);
  r = runTool("ccvfh-describe", args + " --strict");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("b_tiny.pcd"), std::string::npos) << r.err;
}

TEST(DescribeCli, AlsoOutputWritesThePartsAsTheirOwnRunsDo) {
  test::ScratchDir dir;
  const fs::path root = makeDataset(dir);
  const std::string in = shellQuote(root.string()) + " -q --jobs 2";
  auto q = [&](const char* name) { return shellQuote((dir / name).string()); };
  auto r = runTool("ccvfh-describe", in + " --descriptor color-cvfh --output " + q("both.csv") + " --also-output cvfh=" +
                                         q("part.csv") + " --also-output color-hist=" + q("hist.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::pair<std::string, std::string>> parts = {{"part.csv", "cvfh"}, {"hist.csv", "color-hist"}};
  for (const auto& [part, descriptor] : parts) {
    const auto alone = dir / ("alone-" + part);
    r = runTool("ccvfh-describe", in + " --descriptor " + descriptor + " --output " + shellQuote(alone.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(test::readText(dir / part), test::readText(alone)) << descriptor;
    EXPECT_EQ(test::readText(dir / (part + ".json")), test::readText(alone.string() + ".json"));
  }
  r = runTool("ccvfh-describe", in + " --descriptor color-cvfh --output " + q("alone.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::readText(dir / "both.csv"), test::readText(dir / "alone.csv"));
  // Not a part, no '=', or a part without a file of its own: exit 2 before any work, no file.
  for (const std::string& bad : std::vector<std::string>{" --descriptor cvfh --also-output color-hist=" + q("x.csv"),
                                " --also-output vfh=" + q("x.csv"), " --also-output cvfh",
                                " --also-output cvfh=" + q("o.csv"), " --also-output cvfh=-"}) {
    r = runTool("ccvfh-describe", in + " --output " + q("o.csv") + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--also-output"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.csv"));
    EXPECT_FALSE(fs::exists(dir / "o.csv"));
  }
}

TEST(DescribePlot, WritesAPng) {
  test::ScratchDir dir;
  io::saveCloud(dir / "one.pcd", halfCylinder(0.05f, 120, 7));
  auto r = runTool("ccvfh-describe", "plot " + shellQuote((dir / "one.pcd").string()) + " --output " +
                                         shellQuote((dir / "d.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = test::readText(dir / "d.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace ccvfh
