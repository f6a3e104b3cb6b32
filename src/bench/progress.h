// Progress of a benchmark on stderr: a one-line bar redrawn in place on a terminal (iteration,
// attempt, running success rate, time left), plain lines when stderr is not a terminal. Display
// only: the wall clock it reads never reaches a decision or a results file.
#pragma once

#include <chrono>
#include <string>

namespace kittwin::bench {

class ProgressDisplay {
 public:
  enum class Style { kBar, kLines, kQuiet };
  /// kBar if stderr is a terminal, else kLines.
  static Style AutoStyle();

  ProgressDisplay(Style style, int total_iterations, int attempts_per_iteration);
  ~ProgressDisplay();

  /// `done` iterations complete of which the current one has `attempt` attempts so far;
  /// `success` of `counted` attempts succeeded (planner failures left out).
  void Update(int done, int attempt, int success, int counted);
  /// A plain line when an iteration ends (kLines) or nothing (kBar: the bar shows it).
  void IterationDone(int iteration, int placed, int attempts, bool broken, int done);
  void Finish();

  /// "1h02m", "3m07s", "12s".
  static std::string FormatDuration(double seconds);

 private:
  double Elapsed() const;
  Style style_;
  int total_, per_;
  int done_at_start_ = -1;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

}  // namespace kittwin::bench
