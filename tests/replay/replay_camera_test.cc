// ReplayCamera: one frame folder or numbered subfolders played in order (looping or not), the
// recorded pose and colour passed on, and InputErrors for broken recordings (the format's own
// rules are tested in tests/frame_format/frame_folder_test.cc).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "replay/replay_camera.h"

namespace kittwin::replay {
namespace {
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_replay_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void WriteFrame(const fs::path& dir, uint16_t value, bool colour = false) {
  fs::create_directories(dir);
  cv::Mat depth(4, 6, CV_16UC1, cv::Scalar(value));
  depth.at<uint16_t>(1, 2) = 0;
  cv::imwrite((dir / "depth.png").string(), depth);
  if (colour)
    cv::imwrite((dir / "color.png").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(10, 20, 30)));
  std::ofstream(dir / "camera.json")
      << R"({"width": 6, "height": 4, "fx": 583.0, "fy": 579.0, "cx": 3.0, "cy": 2.0,
           "depth_unit_m": 0.001,
           "X_WC": [1,0,0,0.1, 0,1,0,0.2, 0,0,1,0.9, 0,0,0,1]})";
}

TEST(ReplayCameraTest, ReadsOneFrameFolder) {
  const fs::path d = TempDir("one");
  WriteFrame(d, 750, true);
  ReplayCamera cam(d);
  EXPECT_EQ(cam.size(), 1u);
  EXPECT_EQ(cam.Intrinsics().height, 4);
  const DepthFrame f = cam.Capture();
  EXPECT_EQ(f.at(5, 3), 750);
  EXPECT_EQ(f.at(2, 1), 0);
  ASSERT_EQ(f.rgb.size(), 6u * 4 * 3);
  EXPECT_EQ(f.rgb[0], 30);  // RGB order (the PNG is BGR 10, 20, 30)
  ASSERT_TRUE(cam.last_X_WC());
  EXPECT_DOUBLE_EQ(cam.last_X_WC()->translation().z(), 0.9);
  EXPECT_THROW(cam.Capture(), RuntimeFailure);
  fs::remove_all(d);
}

TEST(ReplayCameraTest, PlaysNumberedSubfoldersInOrderAndLoops) {
  const fs::path d = TempDir("many");
  WriteFrame(d / "0001", 600);
  WriteFrame(d / "0000", 500);
  WriteFrame(d / "0002", 700);
  fs::create_directories(d / "notes");
  ReplayCamera cam(d, /*loop=*/true);
  ASSERT_EQ(cam.size(), 3u);
  EXPECT_EQ(cam.Capture().at(0, 0), 500);
  const DepthFrame f = cam.Capture();
  EXPECT_EQ(f.at(0, 0), 600);
  EXPECT_GT(f.timestamp_us, 0);
  EXPECT_EQ(cam.Capture().at(0, 0), 700);
  EXPECT_EQ(cam.Capture().at(0, 0), 500);
  ASSERT_TRUE(cam.last_X_WC());
  fs::remove_all(d);
}

TEST(ReplayCameraTest, BrokenRecordingsAreInputErrors) {
  const fs::path d = TempDir("broken");
  EXPECT_THROW(ReplayCamera cam(d), InputError);  // empty
  WriteFrame(d, 500);
  ReplayCamera cam(d);
  std::ofstream(d / "camera.json") << R"({"width": 6, "height": 4, "fx": 583.0})";
  try {
    cam.Capture();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.json: missing key 'fy'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ReplayCamera again(d), InputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace kittwin::replay
