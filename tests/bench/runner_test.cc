// The benchmark machinery driven by synthetic iterations (tests/bench/synthetic_runner.h): resume
// after a kill, shards merged == one run, --jobs 1 == --jobs 2, broken iterations recorded.
#include "bench/runner.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "common/error.h"
#include "common/file_io.h"
#include "synthetic_runner.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;

const fs::path kFake = fs::path(KITTWIN_BINARY_DIR) / "tests" / "bench_fake_kittwin";

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("kittwin_runner_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

BenchOptions Options(const fs::path& out, int iterations = 6) {
  BenchOptions o;
  o.info.scene = "synthetic.yaml";
  o.info.scene_name = "synthetic";
  o.info.seed = 11;
  o.info.strategy = "paper";
  o.info.iterations = iterations;
  o.info.part_names = testing::SyntheticParts();
  o.out_dir = out;
  o.progress = ProgressMode::kQuiet;
  return o;
}

int Fake(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + kFake.string() + " " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string Summary(const fs::path& dir) { return ReadTextFile(dir / "summary.json"); }

TEST(Runner, WritesEveryFileWithOneAttemptPerPart) {
  const fs::path d = TempDir("files");
  testing::SyntheticRunner runner(11);
  ASSERT_EQ(RunBench(Options(d), &runner), 0);
  for (const char* f : {"run.json", "attempts.jsonl", "summary.json", "attempts.csv", "report.md",
                        "timing.json"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  const RunLog log = ReadRunLog(d / "attempts.jsonl");
  EXPECT_EQ(log.iterations.size(), 6u);
  EXPECT_EQ(log.attempts.size(), 42u);
  const auto s = nlohmann::json::parse(Summary(d));
  EXPECT_EQ(s["iterations"], 6);
  EXPECT_EQ(s["attempts"], 42);
  EXPECT_EQ(s["seed"], 11);
  EXPECT_EQ(s["strategy"], "paper");
  // Pictures of the first iteration only.
  EXPECT_EQ(log.iterations[0].pictures.size(), 1u);
  EXPECT_TRUE(log.iterations[1].pictures.empty());
  EXPECT_TRUE(fs::exists(d / log.iterations[0].pictures[0]));
  fs::remove_all(d);
}

TEST(Runner, RefusesADirectoryHoldingARunUnlessResumed) {
  const fs::path d = TempDir("refuse");
  testing::SyntheticRunner runner(11);
  ASSERT_EQ(RunBench(Options(d, 2), &runner), 0);
  EXPECT_THROW(RunBench(Options(d, 2), &runner), InputError);
  BenchOptions other = Options(d, 2);
  other.resume = true;
  other.info.seed = 12;  // a different run
  EXPECT_THROW(RunBench(other, &runner), InputError);
  fs::remove_all(d);
}

TEST(Runner, ABrokenIterationIsRecordedAndTheRunGoesOn) {
  const fs::path d = TempDir("broken");
  testing::SyntheticRunner runner(11);
  runner.break_at_ = 2;
  ASSERT_EQ(RunBench(Options(d), &runner), kExitBroken);  // it ran, but not every iteration
  const RunLog log = ReadRunLog(d / "attempts.jsonl");
  ASSERT_EQ(log.iterations.size(), 6u);
  EXPECT_TRUE(log.iterations[2].broken);
  EXPECT_EQ(log.iterations[2].error, "synthetic failure");
  EXPECT_FALSE(log.iterations[3].broken);
  int broken = 0;
  for (const auto& a : log.attempts) {
    if (a.iteration != 2) continue;
    if (a.cause == FailureCause::kBroken) {
      ++broken;
      EXPECT_EQ(a.note, "synthetic failure");
    }
  }
  EXPECT_EQ(broken, 5);  // two attempts were made before it threw
  const auto s = nlohmann::json::parse(Summary(d));
  EXPECT_EQ(s["broken_iterations"], 1);
  EXPECT_EQ(s["failures"]["broken"], 5);
  EXPECT_EQ(s["attempts"], 42);
  fs::remove_all(d);
}

TEST(Runner, ShardsMergedInProcessEqualOneRun) {
  const fs::path one = TempDir("one"), merged = TempDir("merged");
  testing::SyntheticRunner runner(11);
  ASSERT_EQ(RunBench(Options(one, 7), &runner), 0);
  std::vector<fs::path> shards;
  for (int k = 0; k < 3; ++k) {
    BenchOptions o = Options(TempDir("shard" + std::to_string(k)), 7);
    o.shard = {k, 3};
    ASSERT_EQ(RunBench(o, &runner), 0);
    shards.push_back(o.out_dir);
  }
  // Merge order does not matter.
  MergeRuns({shards[2], shards[0], shards[1]}, merged);
  EXPECT_EQ(Summary(one), Summary(merged));
  EXPECT_EQ(ReadTextFile(one / "report.md"), ReadTextFile(merged / "report.md"));
  EXPECT_TRUE(fs::exists(merged / "pictures/iteration_0/overview.png"));
  // Overlapping shards are refused.
  EXPECT_THROW(MergeRuns({shards[0], shards[0]}, TempDir("bad")), InputError);
  for (const auto& d : shards) fs::remove_all(d);
  fs::remove_all(one);
  fs::remove_all(merged);
}

TEST(Runner, ResumeOfAPartialLogRerunsTheCutIteration) {
  const fs::path clean = TempDir("clean"), cut = TempDir("cut");
  testing::SyntheticRunner runner(11);
  ASSERT_EQ(RunBench(Options(clean), &runner), 0);
  ASSERT_EQ(RunBench(Options(cut), &runner), 0);
  // Cut the log inside iteration 3 as a kill would (keep its first two attempt lines).
  const std::string text = ReadTextFile(cut / "attempts.jsonl");
  size_t pos = 0;
  int lines = 0;
  while (lines < 3 * 8 + 2) pos = text.find('\n', pos) + 1, ++lines;
  WriteFileAtomic(cut / "attempts.jsonl", text.substr(0, pos) + "{\"type\":\"att");
  fs::remove(cut / "summary.json");
  BenchOptions o = Options(cut);
  o.resume = true;
  ASSERT_EQ(RunBench(o, &runner), 0);
  EXPECT_EQ(Summary(clean), Summary(cut));
  EXPECT_EQ(ReadRunLog(cut / "attempts.jsonl").attempts.size(), 42u);
  fs::remove_all(clean);
  fs::remove_all(cut);
}

TEST(RunnerProcesses, KilledRunResumesToTheSameSummary) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path clean = TempDir("pclean"), killed = TempDir("pkilled");
  const std::string args = "bench --scene s.yaml --iterations 8 --seed 4 --progress quiet";
  ASSERT_EQ(Fake(args + " --out " + clean.string()), 0);
  // The process dies after the 3rd attempt of iteration 5, as under kill -9.
  EXPECT_EQ(Fake(args + " --out " + killed.string(), "KITTWIN_FAKE_DIE=5"), 9);
  const RunLog partial = ReadRunLog(killed / "attempts.jsonl");
  EXPECT_EQ(partial.iterations.size(), 5u);  // 0..4 complete; 3 attempts of 5 on disk too
  EXPECT_FALSE(fs::exists(killed / "summary.json"));
  EXPECT_EQ(Fake(args + " --out " + killed.string()), 2);  // without --resume: refused
  ASSERT_EQ(Fake(args + " --resume --out " + killed.string()), 0);
  EXPECT_EQ(Summary(clean), Summary(killed));
  fs::remove_all(clean);
  fs::remove_all(killed);
}

TEST(RunnerProcesses, JobsOneAndTwoGiveByteIdenticalSummaries) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path j1 = TempDir("j1"), j2 = TempDir("j2"), j3 = TempDir("j3");
  const std::string args = "bench --scene s.yaml --iterations 9 --seed 21 --progress quiet";
  ASSERT_EQ(Fake(args + " --jobs 1 --out " + j1.string()), 0);
  ASSERT_EQ(Fake(args + " --jobs 2 --out " + j2.string()), 0);
  ASSERT_EQ(Fake(args + " --jobs 3 --out " + j3.string()), 0);
  EXPECT_EQ(Summary(j1), Summary(j2));
  EXPECT_EQ(Summary(j1), Summary(j3));
  EXPECT_EQ(ReadTextFile(j1 / "report.md"), ReadTextFile(j2 / "report.md"));
  EXPECT_TRUE(fs::exists(j2 / "jobs/1/attempts.jsonl"));
  EXPECT_TRUE(fs::exists(j2 / "pictures/iteration_0/overview.png"));
  fs::remove_all(j1);
  fs::remove_all(j2);
  fs::remove_all(j3);
}

TEST(RunnerProcesses, ParallelRunKilledThenResumedWithOtherJobs) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path clean = TempDir("qclean"), cut = TempDir("qcut");
  const std::string args = "bench --scene s.yaml --iterations 8 --seed 4 --progress quiet";
  ASSERT_EQ(Fake(args + " --out " + clean.string()), 0);
  // One of two workers dies in iteration 5: the parent reports the failure (exit 1).
  EXPECT_EQ(Fake(args + " --jobs 2 --out " + cut.string(), "KITTWIN_FAKE_DIE=5"), 1);
  ASSERT_EQ(Fake(args + " --jobs 3 --resume --out " + cut.string()), 0);
  EXPECT_EQ(Summary(clean), Summary(cut));
  fs::remove_all(clean);
  fs::remove_all(cut);
}

TEST(RunnerProcesses, BadArgumentsExitTwo) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path d = TempDir("badargs");
  EXPECT_EQ(Fake("bench --scene s.yaml --shard 4/2 --out " + d.string()), 2);
  EXPECT_EQ(Fake("bench --scene s.yaml --jobs 0 --out " + d.string()), 2);
  EXPECT_EQ(Fake("bench --out " + d.string()), 2);
  EXPECT_EQ(Fake("merge " + d.string() + "/nothing --out " + d.string()), 2);
  fs::remove_all(d);
}

// Starts the fake program with `args` (stdout to `out_file`), returns its pid.
pid_t SpawnFake(const std::string& args, const std::string& env, const fs::path& out_file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = "exec env " + env + " " + kFake.string() + " " + args + " > " +
                            out_file.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Waits until the run directory's logs hold at least `n` complete iterations.
bool WaitForIterations(const fs::path& dir, size_t n) {
  for (int k = 0; k < 600; ++k) {
    RunLog log = ReadRunLog(dir / "attempts.jsonl");
    for (int j = 0; j < 4; ++j)
      log.Absorb(ReadRunLog(dir / "jobs" / std::to_string(j) / "attempts.jsonl"));
    if (log.iterations.size() >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int ExitCode(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(RunnerProcesses, BrokenIterationsExitThreeWithTheCount) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path d1 = TempDir("b1"), d2 = TempDir("b2");
  const std::string args = "bench --scene s.yaml --iterations 4 --progress quiet";
  EXPECT_EQ(Fake(args + " --out " + d1.string(), "KITTWIN_FAKE_BREAK=1"), kExitBroken);
  EXPECT_EQ(Fake(args + " --jobs 2 --out " + d2.string(), "KITTWIN_FAKE_BREAK=1"), kExitBroken);
  EXPECT_EQ(Summary(d1), Summary(d2));
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST(RunnerProcesses, WorkersAreCappedAtTheIterations) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path d = TempDir("cap");
  EXPECT_EQ(Fake("bench --scene s.yaml --iterations 1 --jobs 32 --progress quiet --out " +
                 d.string()),
            0);
  EXPECT_FALSE(fs::exists(d / "jobs"));  // one iteration: no worker process at all
  EXPECT_NE(ReadTextFile(d / "run.json").find("\"jobs\": 1"), std::string::npos);
  fs::remove_all(d);
}

TEST(RunnerProcesses, MergeRefusesAnotherRunAndAnIncompleteSet) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path root = TempDir("mergeout");
  const std::string args = "bench --scene s.yaml --iterations 4 --seed 3 --progress quiet";
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(Fake(args + " --shard " + std::to_string(k) + "/2 --out " +
                   (root / ("s" + std::to_string(k))).string()),
              0);
  }
  ASSERT_EQ(Fake("bench --scene s.yaml --iterations 4 --seed 9 --progress quiet --out " +
                 (root / "other").string()),
            0);
  const std::string shards = (root / "s0").string() + " " + (root / "s1").string();
  const std::string other = (root / "other").string();
  EXPECT_EQ(Fake("merge " + shards + " --out " + other), 2);  // holds a different run
  EXPECT_EQ(Fake("merge " + shards + " --out " + other + " --force"), 0);
  EXPECT_EQ(Fake("merge " + shards + " --out " + other), 0);  // the same run again: fine
  const std::string half = (root / "half").string();
  EXPECT_EQ(Fake("merge " + (root / "s0").string() + " --out " + half), kExitIncomplete);
  EXPECT_EQ(Fake("merge " + (root / "s0").string() + " --out " + half + " --partial"), 0);
  fs::remove_all(root);
}

// Ctrl-C: the run stops after the attempt in progress, says how to go on, and --resume gives
// the summary of an uninterrupted run, byte for byte; with one process and with workers.
TEST(RunnerProcesses, InterruptedRunResumesToTheSameSummary) {
  ASSERT_TRUE(fs::exists(kFake)) << kFake;
  const fs::path clean = TempDir("iclean");
  const std::string args = "bench --scene s.yaml --iterations 6 --seed 5 --progress quiet";
  ASSERT_EQ(Fake(args + " --out " + clean.string()), 0);
  for (const std::string jobs : {"1", "2"}) {
    SCOPED_TRACE("--jobs " + jobs);
    const fs::path cut = TempDir("icut" + jobs);
    const fs::path said = TempDir("isaid" + jobs);
    const std::string run = args + " --jobs " + jobs + " --out " + cut.string();
    const pid_t pid = SpawnFake(run, "KITTWIN_FAKE_ATTEMPT_MS=40", said);
    ASSERT_TRUE(WaitForIterations(cut, 1));
    ::kill(pid, SIGINT);
    EXPECT_EQ(ExitCode(pid), kExitInterrupted);
    const std::string text = ReadTextFile(said);
    EXPECT_NE(text.find("interrupted"), std::string::npos) << text;
    EXPECT_NE(text.find("--resume"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(cut / "summary.json"));
    ASSERT_EQ(Fake(run + " --resume"), 0);
    EXPECT_EQ(Summary(clean), Summary(cut));
    fs::remove_all(cut);
    fs::remove(said);
  }
  fs::remove_all(clean);
}

}  // namespace
}  // namespace kittwin::bench
