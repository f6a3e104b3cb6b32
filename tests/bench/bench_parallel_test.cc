// tools/bench-parallel.sh: three shards under GNU parallel, merged, equal one run; a suite's two
// shards merged equal one suite (synthetic iterations and sets through tests/bench/fake_kittwin.cc,
// so it takes seconds).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "common/file_io.h"

namespace {

namespace fs = std::filesystem;

int Shell(const std::string& cmd) {
  const int rc = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(BenchParallel, ThreeShardsUnderGnuParallelEqualOneRun) {
  ASSERT_EQ(Shell("command -v parallel"), 0) << "GNU parallel is not installed (tools/install-deps)";
  const fs::path fake = fs::path(KITTWIN_BINARY_DIR) / "tests" / "bench_fake_kittwin";
  const fs::path root = fs::temp_directory_path() / ("kittwin_bench_parallel_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string args = "--scene s.yaml --iterations 10 --seed 99 --strategy improved";
  ASSERT_EQ(Shell(fake.string() + " bench " + args + " --progress quiet --out " + (root / "one").string()), 0);
  ASSERT_EQ(Shell("KITTWIN=" + fake.string() + " PARALLEL_JOBS=3 " + KITTWIN_SOURCE_DIR +
                "/tools/bench-parallel.sh 3 " + (root / "par").string() + " " + args),
            0);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(fs::exists(root / "par" / ("shard-" + std::to_string(k)) / "attempts.jsonl"));
  EXPECT_EQ(kittwin::ReadTextFile(root / "one" / "summary.json"),
            kittwin::ReadTextFile(root / "par" / "summary.json"));
  EXPECT_EQ(kittwin::ReadTextFile(root / "one" / "report.md"),
            kittwin::ReadTextFile(root / "par" / "report.md"));
  // A shard with a broken iteration ran: every shard is merged and the script exits 3.
  ASSERT_EQ(Shell("KITTWIN_FAKE_BREAK=4 KITTWIN=" + fake.string() + " PARALLEL_JOBS=3 " +
                  KITTWIN_SOURCE_DIR + "/tools/bench-parallel.sh 3 " + (root / "broken").string() +
                  " " + args),
            3);
  EXPECT_TRUE(fs::exists(root / "broken" / "summary.json"));
  // Bad use of the script: exit 2.
  EXPECT_EQ(Shell(std::string(KITTWIN_SOURCE_DIR) + "/tools/bench-parallel.sh x " + (root / "bad").string()), 2);
  fs::remove_all(root);
}

TEST(BenchParallel, ASuiteAsTwoShardsUnderGnuParallelEqualsOneSuite) {
  ASSERT_EQ(Shell("command -v parallel"), 0) << "GNU parallel is not installed (tools/install-deps)";
  const fs::path fake = fs::path(KITTWIN_BINARY_DIR) / "tests" / "bench_fake_kittwin";
  const fs::path root = fs::temp_directory_path() / ("kittwin_suite_parallel_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string args = "--scene s.yaml --sets 5 --set-seed 70 --iterations 2";
  ASSERT_EQ(Shell(fake.string() + " suite " + args + " --out " + (root / "one").string()), 0);
  ASSERT_EQ(Shell("KITTWIN=" + fake.string() + " PARALLEL_JOBS=2 " + KITTWIN_SOURCE_DIR +
                  "/tools/bench-parallel.sh suite 2 " + (root / "par").string() + " " + args),
            0);
  EXPECT_TRUE(fs::exists(root / "par" / "shard-1" / "set-71" / "summary.json"));
  EXPECT_TRUE(fs::exists(root / "par" / "set-74" / "summary.json"));
  EXPECT_EQ(kittwin::ReadTextFile(root / "one" / "suite.json"),
            kittwin::ReadTextFile(root / "par" / "suite.json"));
  EXPECT_EQ(kittwin::ReadTextFile(root / "one" / "suite.md"),
            kittwin::ReadTextFile(root / "par" / "suite.md"));
  EXPECT_EQ(Shell(std::string(KITTWIN_SOURCE_DIR) + "/tools/bench-parallel.sh suite 0 " +
                  (root / "bad").string()),
            2);
  fs::remove_all(root);
}

}  // namespace
