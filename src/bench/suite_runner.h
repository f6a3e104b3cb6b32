// `kittwin suite`'s loop: a benchmark over many generated part sets. Set i (0 <= i < sets) has
// set seed set_seed + i; a SetRunner writes its parts into DIR/sets/set-<seed>.yaml and runs it
// as a bench run (RunBench: workers, resume, progress) into DIR/set-<seed>/, with the set seed as
// its run's seed (the iterations' layouts: Rng::ForIteration(set seed, i)). Then DIR/suite.json
// and suite.md over the shard's finished sets. The twin's SetRunner is bench/sim_suite.h's.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/runner.h"
#include "bench/suite_report.h"

namespace kittwin::bench {

struct SuiteOptions {
  SuiteInfo info;
  std::filesystem::path out_dir;
  int jobs = 1;     // worker processes of each set's run
  Shard shard;      // sets i with i % count == index
  bool resume = false;
  ProgressMode progress = ProgressMode::kAuto;
  int pictures = 1;  // each set saves pictures of its first N iterations
  std::filesystem::path self_exe = "/proc/self/exe";
};

/// Generates and runs one set of a suite.
class SetRunner {
 public:
  virtual ~SetRunner() = default;
  /// Writes set `seed`'s parts (info.family, info.count) as a part-set file at `parts_file`.
  virtual void Generate(const SuiteInfo& info, uint64_t seed,
                        const std::filesystem::path& parts_file) = 0;
  /// Runs the set as RunBench(run, ...) with run.info filled in from the parts (everything else
  /// is filled, worker_args included); returns RunBench's exit code.
  virtual int Run(const SuiteInfo& info, uint64_t seed, const std::filesystem::path& parts_file,
                  BenchOptions run) = 0;
};

/// InputError naming the option and value: sets < 1, a set seed whose last set passes 2^64 - 1,
/// count outside [1, max_count], a family not in `families`, iterations < 1, no --out.
void CheckSuiteInfo(const SuiteInfo& info, const std::filesystem::path& out_dir,
                    const std::vector<std::string>& families, int max_count);

/// Runs the sets of the shard (skipping finished ones with --resume, resuming a cut one) and
/// writes the report over the shard's finished sets. InputError for an --out holding another run
/// (a bench run, another suite, or this suite without --resume). Returns 0, kExitBroken when
/// iterations broke, 1 when a worker failed, kExitInterrupted after a Ctrl-C (go on with --resume).
int RunSuite(const SuiteOptions& options, SetRunner& runner);

}  // namespace kittwin::bench
