// ccvfh-segment --shard I/N: N calls over the same scene list write exactly the folders and
// files of one call, for any N (some shards empty); bad shards are refused with exit 2.
#include <map>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ccvfh {
namespace segment_shards_test {  // named: the unity build puts this file beside the other CLI tests
namespace {
namespace fs = std::filesystem;
using test::runTool;
using test::ScratchDir;
using test::shellQuote;

// Every file under `dir` by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::readText(e.path());
  return out;
}

TEST(CcvfhSegmentShards, ShardsWriteWhatOneCallWrites) {
  ScratchDir dir;
  ASSERT_EQ(runTool("ccvfh-synth", "-q scenes --count 5 --seed 3 --output " + shellQuote((dir / "scenes").string()))
                .exit_code, 0);
  std::string scenes;  // given in reverse: the shards slice the sorted list
  for (int i = 4; i >= 0; --i) scenes += " " + shellQuote((dir / "scenes" / ("scene_00" + std::to_string(i) + ".pcd")).string());
  const auto whole = runTool("ccvfh-segment", "-q" + scenes + " --output " + shellQuote((dir / "whole").string()));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const auto expected = tree(dir / "whole");
  ASSERT_EQ(expected.count("scene_003/segments.json"), 1u);
  for (int n : {1, 3, 7}) {
    const fs::path out = dir / ("n" + std::to_string(n));
    for (int i = 0; i < n; ++i) {
      const auto r = runTool("ccvfh-segment", "-q" + scenes + " --shard " + std::to_string(i) + "/" + std::to_string(n) +
                                                  " --output " + shellQuote(out.string()));
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    EXPECT_EQ(tree(out), expected) << "N = " << n;
  }
  // A one-scene list: shard 1/2 holds it (0/2 is empty) and writes the folder itself, as one call does.
  const auto one = runTool("ccvfh-segment", "-q " + shellQuote((dir / "scenes" / "scene_000.pcd").string()) +
                                                " --shard 1/2 --output " + shellQuote((dir / "one").string()));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "one" / "segments.json"));
}

TEST(CcvfhSegmentShards, RefusesABadShard) {
  ScratchDir dir;
  for (const char* bad : {"3/2", "0/0", "a/2"}) {
    const auto r = runTool("ccvfh-segment", "x.pcd y.pcd --shard " + std::string(bad) + " --output " +
                                                shellQuote((dir / "out").string()));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace segment_shards_test
}  // namespace ccvfh
