// The overviews' picture draws the task's own matches (a swap stays a swap), each pair in the
// right or the wrong style by the verdict it is given.
#include "bench/iteration_pictures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <opencv2/core.hpp>

namespace kittwin::bench {
namespace {

task::Blob BlobWithId(int id) {
  task::Blob b;
  b.id = id;
  return b;
}

// Three objects (ids 10-12) and three holes (ids 20-22); the task gave object 0 hole 1 and
// object 1 hole 0 (a swap), object 2 nothing.
task::TaskReport Swapped() {
  task::TaskReport r;
  for (int i = 0; i < 3; ++i) {
    r.objects.push_back(BlobWithId(10 + i));
    r.holes.push_back(BlobWithId(20 + i));
  }
  r.matches = {1, 0, -1};
  return r;
}

TEST(IterationPicturesTest, DecidedMatchesAreTheTasksOwn) {
  const vision::MatchResult m = DecidedMatches(Swapped());
  ASSERT_EQ(m.matches.size(), 2u);
  EXPECT_EQ(m.matches[0].object, 10);
  EXPECT_EQ(m.matches[0].hole, 21);
  EXPECT_EQ(m.matches[1].object, 11);
  EXPECT_EQ(m.matches[1].hole, 20);
  // Fewer matches than objects, or a hole index the report does not hold: left out.
  task::TaskReport r = Swapped();
  r.matches = {5};
  EXPECT_TRUE(DecidedMatches(r).matches.empty());
}

// A 30 px square detection at (x, y) with the blob's id.
vision::Detection SquareAt(int id, int x, int y) {
  vision::Detection d;
  d.id = id;
  d.contour = {{x, y}, {x + 30, y}, {x + 30, y + 30}, {x, y + 30}};
  d.centroid_px = {x + 15.0, y + 15.0};
  return d;
}

// Pixels of exactly `col` within 3 px of the square at (x, y)'s outline.
int PixelsOfColourOnSquare(const cv::Mat& img, int x, int y, const cv::Vec3b& col) {
  int n = 0;
  for (int v = y - 3; v <= y + 33; ++v)
    for (int u = x - 3; u <= x + 33; ++u) {
      const bool near_edge = std::min({std::abs(u - x), std::abs(u - x - 30), std::abs(v - y),
                                       std::abs(v - y - 30)}) <= 3;
      if (near_edge && img.at<cv::Vec3b>(v, u) == col) ++n;
    }
  return n;
}

TEST(IterationPicturesTest, ThePictureDrawsTheTasksPairsInTheirVerdictsStyle) {
  const task::TaskReport r = Swapped();
  // Objects at x = 10, 130, 250 on the left picture; holes likewise on the right one.
  std::map<int, vision::Detection> detections;
  for (int i = 0; i < 3; ++i) {
    detections[10 + i] = SquareAt(10 + i, 10 + 120 * i, 20);
    detections[20 + i] = SquareAt(20 + i, 10 + 120 * i, 20);
  }
  const auto detection_of = [&](const task::Blob& b) -> const vision::Detection& {
    return detections.at(b.id);
  };
  // The truth: object i belongs in hole i, so both of the task's pairs are wrong.
  int asked = 0;
  const BlobVerdict verdict = [&](const task::Blob& o, const task::Blob& h) {
    ++asked;
    return o.id - 10 == h.id - 20 ? vision::MatchVerdict::kRight : vision::MatchVerdict::kWrong;
  };
  const cv::Mat grey(100, 400, CV_8UC3, cv::Scalar(128, 128, 128));
  const cv::Mat pic = OverviewsMatchesPicture(grey, grey, r, detection_of, verdict);
  ASSERT_EQ(pic.cols, 800);
  EXPECT_EQ(asked, 2);
  const cv::Vec3b magenta(255, 40, 255), white(255, 255, 255);
  for (int i = 0; i < 2; ++i) {  // the swapped pairs: objects 0, 1 and holes 0, 1 (right half)
    EXPECT_GT(PixelsOfColourOnSquare(pic, 10 + 120 * i, 20, magenta), 10) << i;
    EXPECT_GT(PixelsOfColourOnSquare(pic, 400 + 10 + 120 * i, 20, magenta), 10) << i;
    EXPECT_EQ(PixelsOfColourOnSquare(pic, 400 + 10 + 120 * i, 20, white), 0) << i;
  }
  // Object 2 and hole 2 the task did not pair: not outlined.
  EXPECT_EQ(PixelsOfColourOnSquare(pic, 250, 20, magenta), 0);
  EXPECT_EQ(PixelsOfColourOnSquare(pic, 400 + 250, 20, magenta), 0);
  // Had the task paired object i with hole i, the same picture would draw them right (white).
  task::TaskReport right = r;
  right.matches = {0, 1, 2};
  const cv::Mat ok = OverviewsMatchesPicture(grey, grey, right, detection_of, verdict);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(PixelsOfColourOnSquare(ok, 400 + 10 + 120 * i, 20, white), 10) << i;
    EXPECT_EQ(PixelsOfColourOnSquare(ok, 400 + 10 + 120 * i, 20, magenta), 0) << i;
  }
}

}  // namespace
}  // namespace kittwin::bench
