#include "bench/progress.h"
#include "common/elapsed.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace kittwin::bench {

ProgressDisplay::Style ProgressDisplay::AutoStyle() {
  return ::isatty(STDERR_FILENO) ? Style::kBar : Style::kLines;
}

ProgressDisplay::ProgressDisplay(Style style, int total_iterations, int attempts_per_iteration)
    : style_(style),
      total_(total_iterations),
      per_(attempts_per_iteration),
      start_(std::chrono::steady_clock::now()) {}

ProgressDisplay::~ProgressDisplay() { Finish(); }

double ProgressDisplay::Elapsed() const {
  return SecondsSince(start_);
}

std::string ProgressDisplay::FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%lds", s);
  }
  return buf;
}

void ProgressDisplay::Update(int done, int attempt, int success, int counted) {
  if (done_at_start_ < 0) done_at_start_ = done;
  if (style_ != Style::kBar) return;
  const double total_attempts = static_cast<double>(total_) * per_;
  const double now_attempts = static_cast<double>(done) * per_ + attempt;
  const double fraction = total_attempts > 0 ? now_attempts / total_attempts : 1.0;
  const double fresh = now_attempts - static_cast<double>(done_at_start_) * per_;
  const double left =
      fresh > 0 ? Elapsed() / fresh * (total_attempts - now_attempts) : std::nan("");
  constexpr int kWidth = 28;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(filled, '#');
  bar += std::string(kWidth - filled, '.');
  const double rate = counted > 0 ? 100.0 * success / counted : 0.0;
  std::fprintf(stderr, "\r[%s] iteration %d/%d  attempt %d/%d  success %5.1f%%  left %s   ",
               bar.c_str(), std::min(done + 1, total_), total_, attempt, per_, rate,
               FormatDuration(left).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressDisplay::IterationDone(int iteration, int placed, int attempts, bool broken,
                                    int done) {
  if (style_ != Style::kLines) return;
  std::fprintf(stderr, "kittwin bench: iteration %d done (%d/%d): %d of %d attempts placed%s\n",
               iteration, done, total_, placed, attempts, broken ? ", BROKEN" : "");
  std::fflush(stderr);
}

void ProgressDisplay::Finish() {
  if (drawn_) {
    std::fprintf(stderr, "\n");
    drawn_ = false;
  }
}

}  // namespace kittwin::bench
