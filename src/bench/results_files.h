// Writes a run directory's result files from its RunInfo and complete, sorted RunLog:
// summary.json (deterministic), attempts.csv, report.md (the paper's Tables 1-3 beside the twin's),
// plots/*.svg and timing.json (the only file with wall-clock figures). Files are written atomically.
#pragma once

#include <filesystem>
#include <string>

#include "bench/summary.h"

namespace kittwin::bench {

struct TimingInfo {
  double run_wall_s = -1;  // wall time of the whole run, < 0 unknown (e.g. a merge)
  int jobs = 1;
};

/// The CSV text of the attempts (one header line, one line per attempt).
std::string AttemptsCsv(const RunLog& log);

/// report.md's text from the summary (and the log, for the pictures).
std::string ReportMarkdown(const RunInfo& info, const RunLog& log, const nlohmann::ordered_json& summary);

/// timing.json's content.
nlohmann::ordered_json TimingJson(const RunLog& log, const TimingInfo& timing);

/// Writes summary.json, attempts.csv, report.md, plots/*.svg and timing.json into `dir`.
void WriteResults(const std::filesystem::path& dir, const RunInfo& info, const RunLog& log,
                  const TimingInfo& timing);

}  // namespace kittwin::bench
