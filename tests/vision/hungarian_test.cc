// Hungarian assignment: optimal against brute force on random square and rectangular matrices;
// forbidden entries are never chosen.
#include "vision/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "common/rng.h"

namespace kittwin::vision {
namespace {

double BruteForce(const Eigen::MatrixXd& c) {
  // rows <= cols: try every injection of rows into columns.
  std::vector<int> cols(c.cols());
  std::iota(cols.begin(), cols.end(), 0);
  double best = 1e300;
  do {
    double s = 0;
    for (int i = 0; i < c.rows(); ++i) s += c(i, cols[i]);
    best = std::min(best, s);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(HungarianTest, OptimalOnRandomMatrices) {
  Rng rng(5);
  for (int t = 0; t < 60; ++t) {
    const int n = static_cast<int>(rng.UniformInt(1, 6));
    const int m = static_cast<int>(rng.UniformInt(n, 7));
    Eigen::MatrixXd c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = rng.Uniform(0, 10);
    const auto a = SolveAssignment(c);
    double s = 0;
    std::vector<bool> used(m, false);
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(a[i], 0);
      EXPECT_FALSE(used[a[i]]);
      used[a[i]] = true;
      s += c(i, a[i]);
    }
    EXPECT_NEAR(s, BruteForce(c), 1e-9);
    // Tall matrices: the transpose's optimum.
    const auto at = SolveAssignment(c.transpose());
    double st = 0;
    int assigned = 0;
    for (int j = 0; j < m; ++j)
      if (at[j] >= 0) {
        st += c(at[j], j);
        ++assigned;
      }
    EXPECT_EQ(assigned, n);
    EXPECT_NEAR(st, s, 1e-9);
  }
}

TEST(HungarianTest, GreedyIsNotOptimalButThisIs) {
  Eigen::MatrixXd c(2, 2);
  c << 1, 2, 2, 10;  // greedy: row 0 takes col 0 (1), row 1 gets 10: total 11; optimum 4
  const auto a = SolveAssignment(c);
  EXPECT_EQ(a, (std::vector<int>{1, 0}));
}

TEST(HungarianTest, ForbiddenPairsStayUnassigned) {
  Eigen::MatrixXd c(2, 2);
  c << 1, kForbidden, kForbidden, kForbidden;
  EXPECT_EQ(SolveAssignment(c), (std::vector<int>{0, -1}));
  EXPECT_TRUE(SolveAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(SolveAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace kittwin::vision
