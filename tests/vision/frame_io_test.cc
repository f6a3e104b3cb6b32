// Frame IO: a written frame reads back exactly; every malformed PNG or camera.json gives a clear
// InputError naming the file (never a crash).
#include "vision/frame_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::vision {
namespace {

namespace fs = std::filesystem;

PosedFrame SmallFrame() {
  PosedFrame f;
  f.frame.K = {8, 6, 10.0, 11.0, 3.5, 2.5};
  f.frame.depth_mm.resize(48);
  for (int i = 0; i < 48; ++i) f.frame.depth_mm[i] = static_cast<uint16_t>(i % 5 ? 700 + i : 0);
  f.X_WC = PoseFromXyzRpy(0.1, -0.2, 0.9, M_PI, 0.1, 0.3);
  return f;
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_frame_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Encode(const cv::Mat& m) {
  std::vector<uchar> buf;
  cv::imencode(".png", m, buf);
  return std::string(buf.begin(), buf.end());
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FrameIoTest, RoundTrip) {
  const PosedFrame f = SmallFrame();
  const fs::path d = TempDir("roundtrip");
  WritePosedFrame(f, d);
  const PosedFrame g = ReadPosedFrame(d / "depth.png", d / "camera.json");
  EXPECT_EQ(g.frame.depth_mm, f.frame.depth_mm);
  EXPECT_EQ(g.frame.K.width, 8);
  EXPECT_DOUBLE_EQ(g.frame.K.fy, 11.0);
  EXPECT_DOUBLE_EQ(g.frame.K.cx, 3.5);
  EXPECT_TRUE(g.X_WC.isApprox(f.X_WC, 1e-12));
}

TEST(FrameIoTest, DepthUnitIsConverted) {
  CameraInfo c = ParseCameraJson(CameraJson(SmallFrame().frame.K, Pose::Identity()), "c.json");
  c.depth_unit_m = 0.0001;  // 0.1 mm units
  cv::Mat1w m(6, 8, uint16_t{7000});
  const PosedFrame f = DecodeDepthPng(Encode(m), c, "d.png");
  EXPECT_EQ(f.frame.depth_mm[0], 700);
}

TEST(FrameIoTest, BadPngsAreInputErrors) {
  const CameraInfo c = ParseCameraJson(CameraJson(SmallFrame().frame.K, Pose::Identity()), "c.json");
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng("", c, "d.png"); }).find("empty"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng("hello, not a png at all, no no no", c, "d.png"); })
                .find("not a PNG"),
            std::string::npos);
  // All zero.
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng(Encode(cv::Mat1w::zeros(6, 8)), c, "d.png"); })
                .find("zero"),
            std::string::npos);
  // Wrong size.
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng(Encode(cv::Mat1w(7, 8, uint16_t{5})), c, "d.png"); })
                .find("differs"),
            std::string::npos);
  // 8-bit and colour.
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng(Encode(cv::Mat1b(6, 8, uint8_t{5})), c, "d.png"); })
                .find("16-bit"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng(Encode(cv::Mat3w(6, 8, cv::Vec3w(1, 2, 3))), c, "d.png"); })
                .find("16-bit"),
            std::string::npos);
  // Truncated at every length: an InputError each time, never a crash.
  cv::Mat1w big(6, 8);
  cv::randu(big, 1, 60000);
  const std::string png = Encode(big);
  for (size_t n = 0; n + 1 < png.size(); n += 3) {
    EXPECT_THROW(DecodeDepthPng(png.substr(0, n), c, "d.png"), InputError) << n;
  }
  // The message names the file.
  EXPECT_NE(ErrorOf([&] { DecodeDepthPng(png.substr(0, 40), c, "frames/d.png"); }).find("frames/d.png"),
            std::string::npos);
}

TEST(FrameIoTest, BadCameraJsonIsInputError) {
  const std::string good = CameraJson(SmallFrame().frame.K, Pose::Identity());
  EXPECT_NO_THROW(ParseCameraJson(good, "c.json"));
  auto with = [&](const std::string& key, const std::string& value) {
    auto j = good;
    const auto at = j.find("\"" + key + "\"");
    const auto colon = j.find(':', at);
    const auto end = key == "X_WC" ? j.find(']', colon) + 1 : j.find_first_of(",\n}", colon);
    return j.substr(0, colon + 1) + " " + value + j.substr(end);
  };
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"width", "0"},
                                                        {"width", "12.5"},
                                                        {"height", "\"480\""},
                                                        {"fx", "-3"},
                                                        {"cy", "null"},
                                                        {"depth_unit_m", "0"},
                                                        {"X_WC", "[1, 2, 3]"},
                                                        {"X_WC", "[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]"},
                                                        {"X_WC", "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]"}}) {
    const std::string text = with(key, value);
    const std::string e = ErrorOf([&] { ParseCameraJson(text, "cam.json"); });
    EXPECT_NE(e.find("cam.json"), std::string::npos) << key << " = " << value << "\n" << text;
  }
  EXPECT_NE(ErrorOf([] { ParseCameraJson("{\"width\": 640", "cam.json"); }).find("JSON"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseCameraJson("[1, 2]", "cam.json"); }).find("object"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseCameraJson("{}", "cam.json"); }).find("missing key 'width'"),
            std::string::npos);
}

TEST(FrameIoTest, MissingFilesAreInputErrors) {
  const fs::path d = TempDir("missing");
  EXPECT_THROW(ReadPosedFrame(d / "depth.png", d / "camera.json"), InputError);
  WriteFileAtomic(d / "camera.json", CameraJson(SmallFrame().frame.K, Pose::Identity()));
  WriteFileAtomic(d / "depth.png", "");
  EXPECT_THROW(ReadPosedFrame(d / "depth.png", d / "camera.json"), InputError);
}

}  // namespace
}  // namespace kittwin::vision
