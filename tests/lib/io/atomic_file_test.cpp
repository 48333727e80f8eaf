#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "support/test_support.hpp"

namespace ccvfh::io {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  ScratchDir dir;
  writeFileAtomic(dir / "x.txt", "hello");
  EXPECT_EQ(test::readText(dir / "x.txt"), "hello");
  int n = 0;
  for (auto& e : fs::directory_iterator(dir.path())) { (void)e; ++n; }
  EXPECT_EQ(n, 1);
}

TEST(AtomicFile, FailedWriterKeepsOldFile) {
  ScratchDir dir;
  writeFileAtomic(dir / "x.txt", "old");
  EXPECT_THROW(writeAtomicVia(dir / "x.txt", [](const fs::path&) { throw InputError("boom"); }), InputError);
  EXPECT_EQ(test::readText(dir / "x.txt"), "old");
}

TEST(AtomicFile, UnwritableFolderIsInputError) {
  EXPECT_THROW(writeFileAtomic("/proc/ccvfh-cannot-write/x.txt", "x"), InputError);
}

TEST(AtomicFile, FilesThatBelongTogetherAreWrittenAllOrNone) {
  ScratchDir dir;
  test::writeText(dir / "f.csv.json", "old sidecar");
  test::writeText(dir / "f.csv", "old csv");
  // The second file cannot be written: the first must keep its old content.
  EXPECT_THROW(writeFilesAtomic({{dir / "f.csv.json", "new sidecar"}, {dir / "absent" / "f.csv", "new csv"}}), InputError);
  EXPECT_EQ(test::readText(dir / "f.csv.json"), "old sidecar");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 2u);  // no temporary left behind
  writeFilesAtomic({{dir / "f.csv.json", "new sidecar"}, {dir / "f.csv", "new csv"}});
  EXPECT_EQ(test::readText(dir / "f.csv.json"), "new sidecar");
  EXPECT_EQ(test::readText(dir / "f.csv"), "new csv");
}

TEST(JsonFile, BrokenJsonIsInputError) {
  ScratchDir dir;
  test::writeText(dir / "r.json", "{\"a\": ");
  EXPECT_THROW(readJsonFile(dir / "r.json"), InputError);
  test::writeText(dir / "r.json", "{\"a\": \"x\"}");
  const auto j = readJsonFile(dir / "r.json");
  EXPECT_THROW(requireKey<double>(j, "a", dir / "r.json"), InputError);
  EXPECT_THROW(requireKey<double>(j, "b", dir / "r.json"), InputError);
}

}  // namespace
}  // namespace ccvfh::io
