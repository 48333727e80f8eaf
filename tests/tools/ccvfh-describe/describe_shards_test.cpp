// ccvfh-describe --shard I/N and merge: the parts of any N join into the file one process
// writes, byte for byte; every kind of bad part is refused with exit 2, one line and no output.
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ccvfh {
namespace describe_shards_test {  // named: the unity build puts this file beside the other CLI tests
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

std::string q(const fs::path& p) { return shellQuote(p.string()); }

// 6 clouds in 2 categories (1 instance x 3 videos x 1 frame): fewer than some N below, so that
// some shards are empty.
fs::path makeDataset(const ScratchDir& dir) {
  const auto r = runTool("ccvfh-synth", "-q objects --categories apple,lime --instances 1 --frames-per-video 1 "
                                        "--seed 2 --output " + q(dir / "data"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / "data" / "rgbd-dataset";
}

std::string describePart(const ScratchDir& dir, const fs::path& data, const std::string& shard, const std::string& name,
                         const std::string& extra = "") {
  const fs::path out = dir / name;
  const auto r = runTool("ccvfh-describe", "-q " + q(data) + " --shard " + shard + extra + " --output " + q(out));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return q(out);
}

TEST(CcvfhDescribeShards, MergeIsByteIdenticalToOneProcessForAnyN) {
  ScratchDir dir;
  const fs::path data = makeDataset(dir);
  ASSERT_EQ(runTool("ccvfh-describe", "-q " + q(data) + " --output " + q(dir / "whole.csv")).exit_code, 0);
  const std::string whole = test::readText(dir / "whole.csv"), sidecar = test::readText(dir / "whole.csv.json");
  ASSERT_NE(whole.find(",lime,"), std::string::npos);
  for (int n : {1, 3, 7, 9}) {
    std::string parts;
    for (int i = n - 1; i >= 0; --i)  // any order
      parts += " " + describePart(dir, data, std::to_string(i) + "/" + std::to_string(n),
                                  "p" + std::to_string(i) + "-" + std::to_string(n) + ".csv");
    const fs::path merged = dir / ("merged-" + std::to_string(n) + ".csv");
    const auto m = runTool("ccvfh-describe", "merge" + parts + " --output " + q(merged));
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_EQ(test::readText(merged), whole) << "N = " << n;
    EXPECT_EQ(test::readText(merged.string() + ".json"), sidecar) << "N = " << n;
  }
}

// --partial-views: each input followed by its views, and the views shard and merge like inputs.
TEST(CcvfhDescribeShards, PartialViewsAreRowsOfTheirOwnAndShardToo) {
  ScratchDir dir;
  const fs::path data = makeDataset(dir);
  const auto whole = runTool("ccvfh-describe", "-q " + q(data) + " --partial-views 2 --output " + q(dir / "whole.csv"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::string csv = test::readText(dir / "whole.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6 * 3);  // header, 6 clouds x (itself + 2 views)
  EXPECT_NE(csv.find("#view2,lime,"), std::string::npos);
  std::string parts;
  for (int i = 0; i < 4; ++i)
    parts += " " + describePart(dir, data, std::to_string(i) + "/4", "v" + std::to_string(i) + ".csv", " --partial-views 2");
  ASSERT_EQ(runTool("ccvfh-describe", "merge" + parts + " --output " + q(dir / "merged.csv")).exit_code, 0);
  EXPECT_EQ(test::readText(dir / "merged.csv"), csv);
  EXPECT_EQ(test::readText(dir / "merged.csv.json"), test::readText(dir / "whole.csv.json"));
  const auto bad = runTool("ccvfh-describe", "-q " + q(data) + " --partial-views 21 --output " + q(dir / "bad.csv"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.csv"));
}

TEST(CcvfhDescribeShards, RefusesBadShardsAndPartsWithExit2AndNoOutput) {
  ScratchDir dir;
  const fs::path data = makeDataset(dir);
  const std::string p0 = describePart(dir, data, "0/3", "p0.csv"), p1 = describePart(dir, data, "1/3", "p1.csv"),
                    p2 = describePart(dir, data, "2/3", "p2.csv");
  const std::string other = describePart(dir, data, "1/3", "other.csv", " --descriptor cvfh");
  const std::string of4 = describePart(dir, data, "1/4", "of4.csv");
  const fs::path one_file = *fs::directory_iterator(data / "apple" / "apple_1");
  struct Case { std::string args, expect; };
  const Case cases[] = {
      {q(data) + " --shard 3/2 --output " + q(dir / "bad.csv"), "--shard 3/2"},
      {q(data) + " --shard 0/0 --output " + q(dir / "bad.csv"), "--shard 0/0"},
      {q(data) + " --shard 1 --output " + q(dir / "bad.csv"), "expected I/N"},
      {q(data) + " --shard 0/2 --output -", "--shard needs a file --output"},
      {q(one_file) + " " + q(one_file) + " --shard 0/2 --output " + q(dir / "bad.csv"), "is given twice"},
      {"merge " + p0 + " " + p2 + " --output " + q(dir / "bad.csv"), "shard 1/3 is missing"},
      {"merge " + p0 + " " + other + " " + p2 + " --output " + q(dir / "bad.csv"), "from another run"},
      {"merge " + p0 + " " + of4 + " " + p2 + " --output " + q(dir / "bad.csv"), "the shard count N differs"},
      {"merge " + p0 + " " + p1 + " " + p1 + " " + p2 + " --output " + q(dir / "bad.csv"), "given twice"},
      {"merge " + p0 + " " + q(dir / "absent.csv") + " " + p2 + " --output " + q(dir / "bad.csv"), "is missing"},
  };
  for (const Case& c : cases) {
    const auto r = runTool("ccvfh-describe", c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "bad.csv")) << c.args;
    EXPECT_FALSE(fs::exists(dir / "bad.csv.json")) << c.args;
  }
  // A part whose slice was tampered with (an input moved to another part) is refused too.
  std::string side = test::readText(dir / "p1.csv.json");
  const auto at = side.find("\"begin\": ");
  ASSERT_NE(at, std::string::npos) << side;
  side.replace(at, side.find(',', at) - at, "\"begin\": 0");
  test::writeText(dir / "p1.csv.json", side);
  const auto r = runTool("ccvfh-describe", "merge " + p0 + " " + p1 + " " + p2 + " --output " + q(dir / "bad.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.csv"));
}

}  // namespace
}  // namespace describe_shards_test
}  // namespace ccvfh
