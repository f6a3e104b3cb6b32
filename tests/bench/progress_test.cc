#include "bench/progress.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kittwin::bench {
namespace {

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(ProgressDisplay::FormatDuration(12.4), "12s");
  EXPECT_EQ(ProgressDisplay::FormatDuration(187), "3m07s");
  EXPECT_EQ(ProgressDisplay::FormatDuration(3720), "1h02m");
  EXPECT_EQ(ProgressDisplay::FormatDuration(std::nan("")), "?");
}

TEST(Progress, LinesStylePrintsOneLinePerIteration) {
  ::testing::internal::CaptureStderr();
  {
    ProgressDisplay p(ProgressDisplay::Style::kLines, 3, 7);
    p.Update(0, 0, 0, 0);
    p.IterationDone(0, 6, 7, false, 1);
    p.IterationDone(1, 0, 7, true, 2);
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("iteration 0 done (1/3): 6 of 7 attempts placed\n"), std::string::npos);
  EXPECT_NE(err.find("BROKEN"), std::string::npos);
  EXPECT_EQ(err.find('\r'), std::string::npos);
}

TEST(Progress, BarStyleRedrawsInPlace) {
  ::testing::internal::CaptureStderr();
  {
    ProgressDisplay p(ProgressDisplay::Style::kBar, 2, 7);
    p.Update(1, 3, 8, 10);
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.rfind("\r[", 0), 0u);
  EXPECT_NE(err.find("iteration 2/2"), std::string::npos);
  EXPECT_NE(err.find("attempt 3/7"), std::string::npos);
  EXPECT_NE(err.find("80.0%"), std::string::npos);
}

}  // namespace
}  // namespace kittwin::bench
