// `kittwin compare A B`: two result directories side by side (a real-cell run and a twin run of
// the same strategy, or two variants): success rates with their Wilson 95% intervals, overall,
// grasp-and-place, at the end and per part, the failure causes and whether the intervals overlap.
// Reads A/summary.json and B/summary.json; InputError naming the file when one is absent or bad.
#pragma once

#include <filesystem>
#include <string>

namespace kittwin::bench {

/// The comparison as Markdown (deterministic for the same two summaries).
std::string CompareRuns(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace kittwin::bench
