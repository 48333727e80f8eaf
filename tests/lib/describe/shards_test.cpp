#include "describe/shards.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/test_support.hpp"

namespace ccvfh::describe {
namespace shards_test {  // named: the unity build puts this file beside the other describe tests
namespace {
namespace fs = std::filesystem;

std::vector<DescribeItem> items(int n) {
  std::vector<DescribeItem> out;
  for (int i = 0; i < n; ++i) out.push_back({"c" + std::to_string(i) + ".pcd", "c" + std::to_string(i) + ".pcd", "x"});
  return out;
}

TEST(DescribeShards, SliceAndRecord) {
  const ShardSlice s = takeShard(items(10), {1, 3}, {});
  ASSERT_EQ(s.items.size(), 3u);  // items 3, 4, 5
  EXPECT_EQ(s.items[0].id, "c3.pcd");
  EXPECT_EQ(s.record["begin"], 3);
  EXPECT_EQ(s.record["end"], 6);
  EXPECT_EQ(s.record["items"], 10);
  EXPECT_EQ(s.record["ids"].size(), 3u);
  // The fingerprint is of the whole list: every shard of one list carries the same one.
  EXPECT_EQ(takeShard(items(10), {2, 3}, {}).record["inputs"], s.record["inputs"]);
  EXPECT_NE(takeShard(items(11), {1, 3}, {}).record["inputs"], s.record["inputs"]);
}

TEST(DescribeShards, AnIdGivenTwiceIsRefused) {
  auto list = items(4);
  list.push_back(list[1]);
  EXPECT_THROW(takeShard(list, {0, 2}, {}), io::InputError);
}

// Parts written with their records merge into the rows and sidecar of one table, in shard order.
TEST(DescribeShards, MergeJoinsInShardOrder) {
  test::ScratchDir dir;
  const auto list = items(5);
  std::vector<fs::path> parts;
  for (std::size_t i = 0; i < 3; ++i) {
    const ShardSlice s = takeShard(list, {i, 3}, {});
    io::FeatureTable t;
    t.descriptor = "cvfh";
    t.dimension = 2;
    for (const auto& it : s.items) t.addRow(it.id, it.label, {1.0f, static_cast<float>(parts.size())});
    parts.push_back(dir / ("p" + std::to_string(i) + ".csv"));
    io::writeFeatureTable(parts.back(), t, {{"tool", "ccvfh-describe"}, {"skipped", nlohmann::json::array()}, {"shard", s.record}});
  }
  const MergedTable m = mergeShards({parts[2], parts[0], parts[1]});
  ASSERT_EQ(m.table.rows(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.table.ids[i], "c" + std::to_string(i) + ".pcd");
  EXPECT_FALSE(m.extra_sidecar.contains("shard"));
  EXPECT_EQ(m.extra_sidecar["tool"], "ccvfh-describe");
  EXPECT_THROW(mergeShards({parts[0], parts[2]}), io::InputError);
  EXPECT_THROW(mergeShards({parts[0], parts[1], parts[1], parts[2]}), io::InputError);
}

}  // namespace
}  // namespace shards_test
}  // namespace ccvfh::describe
