// A suite's directory (kittwin suite, docs/benchmark.md): DIR/suite-run.json (what was asked, and
// the shard), DIR/sets/set-<seed>.yaml (each set's parts), DIR/set-<seed>/ (each set's bench run)
// and the report (bench/suite_report.h). Reading the finished sets back, and merging the
// directories of a suite's shards. Bad or mismatched directories throw InputError naming them.
#pragma once

#include <filesystem>
#include <vector>

#include "bench/runner.h"
#include "bench/suite_report.h"

namespace kittwin::bench {

/// Writes DIR/suite-run.json.
void WriteSuiteRun(const std::filesystem::path& dir, const SuiteInfo& info, const Shard& shard);
/// Reads DIR/suite-run.json; InputError when absent or malformed.
SuiteInfo ReadSuiteInfo(const std::filesystem::path& dir);
Shard ReadSuiteShard(const std::filesystem::path& dir);

/// DIR/sets/set-<seed>.yaml and DIR/set-<seed>.
std::filesystem::path SetPartsFile(const std::filesystem::path& dir, uint64_t seed);
std::filesystem::path SetRunDir(const std::filesystem::path& dir, uint64_t seed);

/// True when set `seed`'s run in DIR is finished (its summary.json written).
bool SetFinished(const std::filesystem::path& dir, uint64_t seed);

/// The features of the parts in a part-set file (scene::LoadPartSet).
std::vector<PartFeatures> PartSetFeatures(const std::filesystem::path& parts_file);

/// The finished sets of `info` in DIR among those of `shard`, by set index.
std::vector<SuiteSet> ReadFinishedSets(const std::filesystem::path& dir, const SuiteInfo& info,
                                       const Shard& shard);

/// Joins the directories of a suite's shards into `out` (the set runs and parts files copied,
/// the report written over every set present). InputError when they are not shards of one suite,
/// a set is in two of them, or `out` holds another run. Returns 0, or kExitIncomplete when sets
/// are missing (printing which).
int MergeSuites(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace kittwin::bench
