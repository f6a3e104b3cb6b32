// DIR/attempts.jsonl: one JSON object per line, an "attempt" line as each attempt ends and an
// "iteration" line when its iteration ends, each written with one write(2) as soon as it is known,
// so a killed run loses at most the attempt in progress. Reading keeps complete iterations only.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bench/attempt_record.h"

namespace kittwin::bench {

/// The complete iterations of one or more logs, sorted by iteration, attempts by (iteration, order).
struct RunLog {
  std::vector<IterationRecord> iterations;
  std::vector<AttemptRecord> attempts;

  /// Adds `other`'s iterations that are not here yet (first one wins), then sorts.
  void Absorb(const RunLog& other);
  void Sort();
  bool HasIteration(int iteration) const;
};

/// Reads a log. Lines of iterations without an "iteration" line are dropped (an iteration cut by
/// a kill), as is a torn last line. A missing file gives an empty log. A malformed line elsewhere
/// throws InputError naming the file and line.
RunLog ReadRunLog(const std::filesystem::path& path);

/// Writes `log` as a complete attempts.jsonl (atomically): what a resumed or merged run starts from.
void WriteRunLog(const std::filesystem::path& path, const RunLog& log);

/// Appends lines to an attempts.jsonl; every Append is one write(2) of a whole line.
class RunLogWriter {
 public:
  explicit RunLogWriter(const std::filesystem::path& path);  // opens for append, creates if absent
  ~RunLogWriter();
  RunLogWriter(const RunLogWriter&) = delete;
  RunLogWriter& operator=(const RunLogWriter&) = delete;

  void Append(const AttemptRecord& a);
  void Append(const IterationRecord& r);

 private:
  void AppendLine(const std::string& line);
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace kittwin::bench
