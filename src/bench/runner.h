// The benchmark loop: runs the iterations of a shard through an IterationRunner, appending every
// attempt to DIR/attempts.jsonl as it ends, catching exceptions at the iteration boundary only (a
// throwing iteration is recorded as broken and the run goes on), resuming a cut run, spreading a
// run over worker processes (the program itself re-executed with --shard) and merging shards.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bench/results_files.h"

namespace kittwin::bench {

/// Iterations i with i % count == index (0 <= index < count).
struct Shard {
  int index = 0;
  int count = 1;
  bool Contains(int i) const { return i % count == index; }
  std::string ToString() const { return std::to_string(index) + "/" + std::to_string(count); }
};
/// Parses "K/N"; InputError naming the option and value otherwise.
Shard ParseShard(const std::string& text);

/// Receives each attempt as soon as it is scored.
class AttemptSink {
 public:
  virtual void Record(const AttemptRecord& attempt) = 0;

 protected:
  ~AttemptSink() = default;
};

/// What a finished iteration reports besides its attempts.
struct IterationOutcome {
  double sim_s = 0;
  std::map<std::string, double>
      timing_s;                        // wall-clock by stage (physics, render, vision, planning)
  std::vector<std::string> pictures;   // PNGs saved, relative to the run directory
  std::vector<std::string> disturbed;  // placed parts out of their pockets at the end
};

/// One iteration of the benchmark: a fresh cell from (seed, iteration), the task, the scoring.
class IterationRunner {
 public:
  virtual ~IterationRunner() = default;
  /// Runs iteration `iteration`, calling sink.Record for every attempt in order, with order =
  /// 0, 1, ... If `picture_dir` is not empty, saves pictures there (relative paths are returned
  /// relative to `run_dir`). May throw: the iteration is then recorded as broken.
  virtual IterationOutcome Run(int iteration, const std::filesystem::path& run_dir,
                               const std::filesystem::path& picture_dir, AttemptSink& sink) = 0;
};

enum class ProgressMode { kAuto, kBar, kLines, kQuiet };

struct BenchOptions {
  RunInfo info;  // scene, seed, strategy, iterations, part names
  std::filesystem::path out_dir;
  int jobs = 1;
  Shard shard;
  bool resume = false;
  ProgressMode progress = ProgressMode::kAuto;
  int picture_iterations = 1;  // save pictures of the first N iterations
  /// The program and arguments that run this benchmark in a worker, without --jobs, --shard,
  /// --out, --resume and --progress (added per worker). Needed when jobs > 1.
  std::filesystem::path self_exe = "/proc/self/exe";
  std::vector<std::string> worker_args;
};

/// Exit codes of a run besides 0 (every iteration ran), 1 (a failure, such as a worker process
/// that died) and 2 (bad input): some iterations broke; the run was interrupted (SIGINT).
constexpr int kExitBroken = 3;
constexpr int kExitInterrupted = 130;

/// Runs the benchmark and writes every result file into options.out_dir. With jobs > 1, spawns
/// min(jobs, iterations of the shard) worker processes into out_dir/jobs/<j> and merges them;
/// `runner` may then be null. Throws InputError for bad options, a directory holding another run
/// or an --out that cannot be written. Prints the last line (iterations run and broken) and
/// returns 0, kExitBroken, 1 when a worker process failed, or kExitInterrupted after a Ctrl-C
/// (the attempt in progress ends, its iteration is dropped, the complete ones stay for --resume).
int RunBench(const BenchOptions& options, IterationRunner* runner);

struct MergeOptions {
  bool force = false;    // --force: overwrite an --out holding a different run
  bool partial = false;  // --partial: a set of shards without every iteration is fine
};

/// Exit code of a merge whose shards lack some iterations (without --partial).
constexpr int kExitIncomplete = 4;

/// Joins run directories (shards of one run) into `out`: the same files one run would give.
/// InputError if they are not shards of the same run, overlap, or `out` holds a different run
/// (unless options.force). Prints the last line and returns 0 when every iteration is present
/// and none broke, kExitIncomplete when some are missing (unless options.partial), else
/// kExitBroken when some broke.
int MergeRuns(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
              const MergeOptions& options = {});

/// Reads DIR/run.json; InputError if absent or malformed.
RunInfo ReadRunInfo(const std::filesystem::path& dir);

}  // namespace kittwin::bench
