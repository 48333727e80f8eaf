// SCALE=small Table I through a real single-node Slurm cluster (scripts/slurm/cluster.sh,
// scripts/slurm/table1.sh) against the same table run here: every output byte-identical; a
// failed shard fails its merge naming the shard; resubmitting reruns only that shard. Skipped,
// saying why, where the daemons cannot start (not root, Slurm not installed: CI installs it
// with scripts/install-deps.sh --slurm). The cluster is shut down whatever happens.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ccvfh {
namespace slurm_test {
namespace {
namespace fs = std::filesystem;
using test::ScratchDir;
using test::shellQuote;

const std::string kSource = CCVFH_SOURCE_DIR;

int sh(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : 128;
}

// Starts the cluster in `dir`; stops it when it goes out of scope, test passed or not.
class Cluster {
 public:
  explicit Cluster(const fs::path& dir) : dir_(dir) {
    status_ = sh("CCVFH_CLUSTER_OWNER=" + std::to_string(getpid()) + " " + shellQuote(kSource + "/scripts/slurm/cluster.sh") + " start " + shellQuote(dir.string()) + " 2>" +
                 shellQuote((dir.parent_path() / "cluster.log").string()));
  }
  ~Cluster() { sh(shellQuote(kSource + "/scripts/slurm/cluster.sh") + " stop " + shellQuote(dir_.string())); }
  int status() const { return status_; }
  std::string conf() const { return (dir_ / "slurm.conf").string(); }

 private:
  fs::path dir_;
  int status_ = -1;
};

// Runs `script` with `args` in `cwd` (so both runs see the same relative paths), output in `log`.
int runIn(const fs::path& cwd, const std::string& env, const std::string& script, const fs::path& log) {
  return sh("cd " + shellQuote(cwd.string()) + " && BIN=" + shellQuote(CCVFH_TOOL_DIR) + " " + env + " " +
            shellQuote(kSource + "/scripts/" + script) + " data out " +
            shellQuote(kSource + "/data-manifests/synth-table1-small.json") + " >" + shellQuote(log.string()) + " 2>&1");
}

// Every file the local run wrote (but the .step stamps, which hold the commands), compared.
void expectSameOutputs(const fs::path& local, const fs::path& slurm) {
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(local)) {
    if (!e.is_regular_file() || e.is_symlink() || e.path().extension() == ".step") continue;
    const fs::path rel = fs::relative(e.path(), local), other = slurm / rel;
    ASSERT_TRUE(fs::exists(other)) << rel << " is missing from the Slurm run";
    EXPECT_EQ(test::readText(e.path()), test::readText(other)) << rel << " differs";
    ++compared;
  }
  EXPECT_GE(compared, 20u);  // features, splits, models, metrics, tables of both descriptors
}

TEST(SlurmTable1, ShardedOnSlurmIsByteIdenticalToTheLocalRun) {
#if defined(__SANITIZE_ADDRESS__)
  // The shard and merge code runs under the sanitizers in the tools' own tests; here the same
  // binaries would only be slower (224 s against 74 s in CI), and the release run covers the cluster.
  GTEST_SKIP() << "sanitizer build: the Slurm pipeline test runs in the release build";
#endif
  ScratchDir dir;
  fs::create_directories(dir / "cluster");
  Cluster cluster(dir / "cluster");
  if (cluster.status() == 77)
    GTEST_SKIP() << "no Slurm cluster here: " << test::readText(dir / "cluster.log");
  ASSERT_EQ(cluster.status(), 0) << test::readText(dir / "cluster.log");

  // The SCALE=small Table I data, as Makefile.datasets makes it.
  ASSERT_EQ(sh("make -s -C " + shellQuote(kSource) + " -f Makefile.datasets synth-table1 SYNTH_SCALE=small JOBS=2 BIN=" +
               shellQuote(CCVFH_TOOL_DIR) + " DATA=" + shellQuote((dir / "data").string()) + " >/dev/null 2>&1"), 0);
  for (const char* run : {"local", "slurm"}) {
    fs::create_directories(dir / run);
    fs::create_directory_symlink(dir / "data" / "synth-table1", dir / run / "data");
  }
  ASSERT_EQ(runIn(dir / "local", "JOBS=2", "table1.sh", dir / "local.log"), 0) << test::readText(dir / "local.log");
  const std::string slurm_env =
      "SLURM_CONF=" + shellQuote(cluster.conf()) + " CCVFH_SLURM_WAIT=1 CCVFH_SLURM_WIDTH=3 CCVFH_SLURM_TIMEOUT=240";
  ASSERT_EQ(runIn(dir / "slurm", slurm_env, "slurm/table1.sh", dir / "slurm.log"), 0) << test::readText(dir / "slurm.log");
  expectSameOutputs(dir / "local" / "out", dir / "slurm" / "out");

  // A shard that fails: one cloud of shard 1/3 (items 168-335 of 504, the food boxes) unreadable.
  const fs::path selected = dir / "slurm" / "out" / "selected" / "rgbd-dataset" / "food_box";
  const fs::path cloud = *fs::directory_iterator(*fs::directory_iterator(selected));
  const fs::path target = fs::read_symlink(cloud);
  fs::remove(cloud);
  test::writeText(cloud, "not a point cloud\n");
  fs::remove(dir / "slurm" / "out" / "cvfh" / "parts" / "features-1-of-3.csv");
  fs::remove(dir / "slurm" / "out" / "cvfh" / "features.csv");
  EXPECT_EQ(runIn(dir / "slurm", slurm_env, "slurm/table1.sh", dir / "failed.log"), 2) << test::readText(dir / "failed.log");
  const std::string failed = test::readText(dir / "failed.log");
  EXPECT_NE(failed.find("shard 1/3 is missing"), std::string::npos) << failed;
  EXPECT_FALSE(fs::exists(dir / "slurm" / "out" / "cvfh" / "features.csv"));

  // Mended and resubmitted: that shard and the merge run again, nothing else.
  fs::remove(cloud);
  fs::create_symlink(target, cloud);
  const std::string again_env = slurm_env + " CCVFH_SLURM_WORK=" + shellQuote((dir / "again-jobs").string());
  ASSERT_EQ(runIn(dir / "slurm", again_env, "slurm/table1.sh", dir / "again.log"), 0) << test::readText(dir / "again.log");
  std::vector<std::string> ran;
  for (const auto& e : fs::directory_iterator(dir / "again-jobs")) {
    const std::string text = test::readText(e.path());
    for (auto at = text.find("table1: run  "); at != std::string::npos; at = text.find("table1: run  ", at + 1))
      ran.push_back(text.substr(at + 13, text.find('\n', at) - at - 13));
  }
  std::sort(ran.begin(), ran.end());
  EXPECT_EQ(ran, (std::vector<std::string>{"describe cvfh 1/3", "merge describe cvfh"}));
  expectSameOutputs(dir / "local" / "out", dir / "slurm" / "out");
}

}  // namespace
}  // namespace slurm_test
}  // namespace ccvfh
