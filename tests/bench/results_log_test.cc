#include "bench/results_log.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_results_log_" + name + "_" +
                                                  std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

AttemptRecord Attempt(int iteration, int order) {
  AttemptRecord a;
  a.iteration = iteration;
  a.order = order;
  a.part = order;
  a.part_name = "p" + std::to_string(order);
  a.cause = FailureCause::kNone;
  return a;
}

IterationRecord Iteration(int i, int attempts) {
  IterationRecord r;
  r.iteration = i;
  r.attempts = attempts;
  return r;
}

TEST(RunLog, KeepsCompleteIterationsAndDropsAPartialOne) {
  const fs::path d = TempDir("partial");
  {
    RunLogWriter w(d / "a.jsonl");
    w.Append(Attempt(0, 0));
    w.Append(Attempt(0, 1));
    w.Append(Iteration(0, 2));
    w.Append(Attempt(1, 0));  // iteration 1 never finished
  }
  const RunLog log = ReadRunLog(d / "a.jsonl");
  ASSERT_EQ(log.iterations.size(), 1u);
  EXPECT_EQ(log.attempts.size(), 2u);
  EXPECT_TRUE(log.HasIteration(0));
  EXPECT_FALSE(log.HasIteration(1));
}

TEST(RunLog, DropsATornLastLineButRejectsABadLineInside) {
  const fs::path d = TempDir("torn");
  {
    RunLogWriter w(d / "a.jsonl");
    w.Append(Attempt(0, 0));
    w.Append(Iteration(0, 1));
  }
  {
    std::ofstream out(d / "a.jsonl", std::ios::app);
    out << "{\"type\":\"attempt\",\"iter";  // killed mid-write
  }
  EXPECT_EQ(ReadRunLog(d / "a.jsonl").iterations.size(), 1u);
  {
    std::ofstream out(d / "b.jsonl");
    out << "garbage\n" << ToJson(Iteration(0, 0)).dump() << "\n";
  }
  try {
    ReadRunLog(d / "b.jsonl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.jsonl: line 1"), std::string::npos);
  }
  EXPECT_TRUE(ReadRunLog(d / "missing.jsonl").iterations.empty());
}

TEST(RunLog, SortsInterleavedIterationsAndRoundTrips) {
  const fs::path d = TempDir("sort");
  {
    RunLogWriter w(d / "a.jsonl");
    w.Append(Attempt(4, 0));
    w.Append(Attempt(4, 1));
    w.Append(Iteration(4, 2));
    w.Append(Attempt(1, 0));
    w.Append(Iteration(1, 1));
  }
  const RunLog log = ReadRunLog(d / "a.jsonl");
  ASSERT_EQ(log.iterations.size(), 2u);
  EXPECT_EQ(log.iterations[0].iteration, 1);
  EXPECT_EQ(log.attempts[0].iteration, 1);
  EXPECT_EQ(log.attempts[2].order, 1);
  WriteRunLog(d / "b.jsonl", log);
  const std::string b = ReadTextFile(d / "b.jsonl");
  WriteRunLog(d / "c.jsonl", ReadRunLog(d / "b.jsonl"));
  EXPECT_EQ(b, ReadTextFile(d / "c.jsonl"));
}

TEST(RunLog, AbsorbKeepsTheFirstCopyOfAnIteration) {
  RunLog a, b;
  a.iterations = {Iteration(0, 1)};
  a.attempts = {Attempt(0, 0)};
  b.iterations = {Iteration(0, 1), Iteration(2, 1)};
  AttemptRecord other = Attempt(0, 0);
  other.note = "second copy";
  b.attempts = {other, Attempt(2, 0)};
  a.Absorb(b);
  ASSERT_EQ(a.iterations.size(), 2u);
  ASSERT_EQ(a.attempts.size(), 2u);
  EXPECT_EQ(a.attempts[0].note, "");
  EXPECT_EQ(a.attempts[1].iteration, 2);
}

TEST(RunLog, DuplicateIterationInOneFileIsAnError) {
  const fs::path d = TempDir("dup");
  {
    RunLogWriter w(d / "a.jsonl");
    w.Append(Iteration(0, 0));
    w.Append(Iteration(0, 0));
  }
  EXPECT_THROW(ReadRunLog(d / "a.jsonl"), InputError);
}

}  // namespace
}  // namespace kittwin::bench
