// Frame files: depth.png round-trips 16-bit millimetres exactly, color.png the RGB, camera.json
// and truth.json have the agreed keys, cloud.ply holds the valid pixels as world points.
#include "render/frame_writer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::render {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("kittwin_frame_writer_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

PosedFrame MakeFrame() {
  PosedFrame pf;
  DepthFrame& f = pf.frame;
  f.K.width = 8;
  f.K.height = 6;
  f.K.fx = 10;
  f.K.fy = 11;
  f.K.cx = 3.5;
  f.K.cy = 2.5;
  f.depth_mm.assign(48, 0);
  f.rgb.assign(48 * 3, 0);
  for (int i = 0; i < 48; ++i) {
    if (i % 3 != 0) f.depth_mm[i] = static_cast<uint16_t>(500 + 17 * i);
    f.rgb[3 * i] = static_cast<uint8_t>(i);
    f.rgb[3 * i + 1] = static_cast<uint8_t>(2 * i);
    f.rgb[3 * i + 2] = 200;
  }
  f.depth_mm[47] = 65535;
  pf.X_WC = PoseFromXyzRpy(0.1, -0.2, 0.9, M_PI, 0.1, 0.3);
  return pf;
}

TEST(FrameWriter, WritesTheAgreedFiles) {
  const auto dir = TempDir("files");
  const PosedFrame pf = MakeFrame();
  WriteFrame(dir, pf);

  const cv::Mat depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, 8);
  ASSERT_EQ(depth.rows, 6);
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 8; ++u) EXPECT_EQ(depth.at<uint16_t>(v, u), pf.frame.at(u, v));

  const cv::Mat bgr = cv::imread((dir / "color.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 2)[2], pf.frame.rgb[3 * 10]);  // R
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 2)[1], pf.frame.rgb[3 * 10 + 1]);
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 2)[0], 200);

  const auto cam = nlohmann::json::parse(ReadTextFile(dir / "camera.json"));
  EXPECT_EQ(cam["width"], 8);
  EXPECT_EQ(cam["height"], 6);
  EXPECT_EQ(cam["fx"], 10.0);
  EXPECT_EQ(cam["fy"], 11.0);
  EXPECT_EQ(cam["cx"], 3.5);
  EXPECT_EQ(cam["cy"], 2.5);
  EXPECT_EQ(cam["depth_unit_m"], 0.001);
  ASSERT_EQ(cam["X_WC"].size(), 16u);
  std::array<double, 16> m{};
  for (int i = 0; i < 16; ++i) m[i] = cam["X_WC"][i];
  EXPECT_TRUE(FromRowMajor(m).isApprox(pf.X_WC, 1e-12));
  EXPECT_DOUBLE_EQ(m[3], 0.1);  // row-major: translation x is element 3

  // cloud.ply: header, then 15 bytes per valid pixel.
  const std::string ply = ReadTextFile(dir / "cloud.ply");
  int valid = 0;
  for (uint16_t d : pf.frame.depth_mm) valid += d != 0;
  EXPECT_NE(ply.find("element vertex " + std::to_string(valid) + "\n"), std::string::npos);
  const size_t body = ply.find("end_header\n") + 11;
  ASSERT_EQ(ply.size() - body, static_cast<size_t>(valid) * 15);
  float xyz[3];
  std::memcpy(xyz, ply.data() + body, 12);  // the first valid pixel: u = 1, v = 0
  const double z = pf.frame.at(1, 0) * 1e-3;
  const Eigen::Vector3d p_W = pf.X_WC * Eigen::Vector3d(z * (1 - 3.5) / 10, z * (0 - 2.5) / 11, z);
  EXPECT_NEAR(xyz[0], p_W.x(), 1e-6);
  EXPECT_NEAR(xyz[1], p_W.y(), 1e-6);
  EXPECT_NEAR(xyz[2], p_W.z(), 1e-6);
}

TEST(FrameWriter, TruthHasPartsBoxAndPockets) {
  const auto dir = TempDir("truth");
  FrameTruth t;
  t.parts = {{"No.1", PoseFromXyzRpy(0.5, -0.3, 0, 0, 0, 0.2)}, {"No.2", Pose::Identity()}};
  t.X_WB = PoseFromXyzRpy(0.6, 0.3, 0, 0, 0, 0.05);
  t.pockets = {{1, PoseFromXyzRpy(0.62, 0.31, 0.03, 0, 0, 0.05)}, {0, Pose::Identity()}};
  WriteTruth(dir, t);
  const auto j = nlohmann::json::parse(ReadTextFile(dir / "truth.json"));
  ASSERT_EQ(j["parts"].size(), 2u);
  EXPECT_EQ(j["parts"][0]["name"], "No.1");
  EXPECT_EQ(j["parts"][0]["X_WP"].size(), 16u);
  EXPECT_DOUBLE_EQ(j["parts"][0]["X_WP"][3].get<double>(), 0.5);
  EXPECT_EQ(j["box"]["X_WB"].size(), 16u);
  ASSERT_EQ(j["box"]["pockets"].size(), 2u);
  EXPECT_EQ(j["box"]["pockets"][0]["part"], 1);
  EXPECT_EQ(j["box"]["pockets"][0]["part_name"], "No.2");
  EXPECT_DOUBLE_EQ(j["box"]["pockets"][0]["X_WH"][11].get<double>(), 0.03);
}

TEST(FrameWriter, NoColourNoColourFileAndPreview) {
  const auto dir = TempDir("nocolour");
  PosedFrame pf = MakeFrame();
  pf.frame.rgb.clear();
  WriteFrame(dir, pf);
  EXPECT_FALSE(std::filesystem::exists(dir / "color.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "cloud.ply"));
  WriteDepthPreview(dir / "preview.png", pf.frame);
  const cv::Mat p = cv::imread((dir / "preview.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(p.type(), CV_8UC1);
  EXPECT_EQ(p.at<uint8_t>(0, 0), 0);    // no data is black
  EXPECT_EQ(p.at<uint8_t>(0, 1), 255);  // the nearest is brightest
}

TEST(FrameWriter, OutputPathThatIsAFileIsAClearError) {
  const auto dir = TempDir("isfile");
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "f", "x");
  EXPECT_THROW(WriteFrame(dir / "f", MakeFrame()), InputError);
}

}  // namespace
}  // namespace kittwin::render
