// Debug sink: pictures land as PNGs in the directory; base pictures are remembered per view.
#include "vision/debug_sink.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace kittwin::vision {
namespace {

TEST(DebugSinkTest, WritesPngs) {
  const auto dir = std::filesystem::temp_directory_path() / "kittwin_debug_sink_test";
  std::filesystem::remove_all(dir);
  DebugSink s(dir);
  s.Save("a", cv::Mat(10, 20, CV_8UC3, cv::Scalar(1, 2, 3)));
  ASSERT_EQ(s.written().size(), 1u);
  const cv::Mat back = cv::imread((dir / "a.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(back.cols, 20);
  EXPECT_TRUE(s.Base(ViewKind::kHoles).empty());
  s.SetBase(ViewKind::kHoles, back);
  EXPECT_EQ(s.Base(ViewKind::kHoles).rows, 10);
  EXPECT_EQ(s.Detections(ViewKind::kObjects), nullptr);
  EXPECT_THROW(s.Save("empty", cv::Mat()), std::runtime_error);
}

}  // namespace
}  // namespace kittwin::vision
