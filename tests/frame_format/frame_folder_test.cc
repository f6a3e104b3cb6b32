// The recorded-frame folder's rules: a written folder reads back exactly (depth, colour, camera,
// pose); X_WC and color.png are optional in a folder but X_WC is demanded by ReadPosedFrame; every
// missing or malformed key or file gives an InputError naming the file and the key (never a crash).
#include "frame_format/frame_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::frame_format {
namespace {

namespace fs = std::filesystem;

PosedFrame SmallFrame(bool colour = false) {
  PosedFrame f;
  f.frame.K = {8, 6, 10.0, 11.0, 3.5, 2.5};
  f.frame.depth_mm.resize(48);
  for (int i = 0; i < 48; ++i) f.frame.depth_mm[i] = static_cast<uint16_t>(i % 5 ? 700 + i : 0);
  if (colour) {
    for (int i = 0; i < 48; ++i) f.frame.rgb.insert(f.frame.rgb.end(), {uint8_t(i), 20, 200});
  }
  f.X_WC = PoseFromXyzRpy(0.1, -0.2, 0.9, M_PI, 0.1, 0.3);
  return f;
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_frame_folder_" + name);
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

// The good camera.json with `key` set to `value` (JSON text), or removed when `value` is empty.
std::string CameraWith(const std::string& key, const std::string& value) {
  auto j = nlohmann::json::parse(CameraJson(SmallFrame().frame.K, Pose::Identity()));
  if (value.empty()) {
    j.erase(key);
  } else {
    j[key] = nlohmann::json::parse(value);
  }
  return j.dump();
}

TEST(FrameFolderTest, AWrittenFolderReadsBackExactly) {
  const PosedFrame f = SmallFrame(/*colour=*/true);
  const fs::path d = TempDir("roundtrip");
  WriteFrameFolder(d, f);
  const RecordedFrame r = ReadFrameFolder(d);
  EXPECT_EQ(r.frame.depth_mm, f.frame.depth_mm);
  EXPECT_EQ(r.frame.rgb, f.frame.rgb);
  EXPECT_EQ(r.frame.K.width, 8);
  EXPECT_DOUBLE_EQ(r.frame.K.fy, 11.0);
  EXPECT_DOUBLE_EQ(r.frame.K.cx, 3.5);
  ASSERT_TRUE(r.X_WC);
  EXPECT_TRUE(r.X_WC->isApprox(f.X_WC, 1e-12));
  const PosedFrame g = ReadPosedFrame(d / "depth.png", d / "camera.json");
  EXPECT_EQ(g.frame.depth_mm, f.frame.depth_mm);
  EXPECT_TRUE(g.X_WC.isApprox(f.X_WC, 1e-12));
  EXPECT_EQ(ListFrameFolders(d), std::vector<fs::path>{d});
}

TEST(FrameFolderTest, PoseColourAndTimestampAreOptional) {
  const fs::path d = TempDir("optional");
  WriteFrameFolder(d, SmallFrame());
  EXPECT_FALSE(fs::exists(d / "color.png"));
  WriteFileAtomic(d / "camera.json", CameraWith("X_WC", ""));
  const RecordedFrame r = ReadFrameFolder(d);
  EXPECT_FALSE(r.X_WC);
  EXPECT_TRUE(r.frame.rgb.empty());
  EXPECT_EQ(r.frame.timestamp_us, 0);
  // A reader that needs the camera pose says which key is missing.
  EXPECT_NE(ErrorOf([&] { ReadPosedFrame(d / "depth.png", d / "camera.json"); })
                .find("camera.json: missing key 'X_WC'"),
            std::string::npos);
  WriteFileAtomic(d / "camera.json", CameraWith("timestamp_us", "123456"));
  EXPECT_EQ(ReadFrameFolder(d).frame.timestamp_us, 123456);
}

TEST(FrameFolderTest, NumberedSubfoldersAreListedInNameOrder) {
  const fs::path d = TempDir("many");
  for (const char* n : {"0001", "0000", "0002"}) WriteFrameFolder(d / n, SmallFrame());
  fs::create_directories(d / "notes");
  EXPECT_EQ(ListFrameFolders(d), (std::vector<fs::path>{d / "0000", d / "0001", d / "0002"}));
  EXPECT_NE(ErrorOf([&] { ListFrameFolders(d / "notes"); }).find("holds no depth.png"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ListFrameFolders(d / "none"); }).find("not a directory"),
            std::string::npos);
}

TEST(FrameFolderTest, DepthUnitIsConverted) {
  CameraInfo c = ParseCameraJson(CameraJson(SmallFrame().frame.K, Pose::Identity()), "c.json");
  c.depth_unit_m = 0.0001;  // 0.1 mm units
  cv::Mat1w m(6, 8, uint16_t{7000});
  EXPECT_EQ(DecodeDepthPng(Encode(m), c, "d.png").depth_mm[0], 700);
}

TEST(FrameFolderTest, EachMissingOrMalformedKeyNamesFileAndKey) {
  EXPECT_NO_THROW(ParseCameraJson(CameraWith("fx", "10.0"), "cam.json"));
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"width", ""},
           {"width", "0"},
           {"width", "12.5"},
           {"height", "\"480\""},
           {"height", "9000"},
           {"fx", ""},
           {"fx", "-3"},
           {"fy", "0"},
           {"cx", ""},
           {"cy", "null"},
           {"depth_unit_m", "0"},
           {"depth_unit_m", "2"},
           {"X_WC", "[1, 2, 3]"},
           {"X_WC", "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,\"1\"]"},
           {"X_WC", "[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]"},
           {"X_WC", "[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]"},
           {"timestamp_us", "1.5"}}) {
    const std::string e = ErrorOf([&] { ParseCameraJson(CameraWith(key, value), "cam.json"); });
    EXPECT_NE(e.find("cam.json"), std::string::npos) << key << " = " << value;
    EXPECT_NE(e.find("'" + key + "'"), std::string::npos) << key << " = " << value << ": " << e;
  }
  EXPECT_NE(ErrorOf([] { ParseCameraJson("{\"width\": 640", "cam.json"); }).find("JSON"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseCameraJson("[1, 2]", "cam.json"); }).find("object"),
            std::string::npos);
}

TEST(FrameFolderTest, BadDepthPngsNameTheFile) {
  const CameraInfo c = ParseCameraJson(CameraJson(SmallFrame().frame.K, Pose::Identity()), "c");
  auto error = [&](const std::string& png) { return ErrorOf([&] { DecodeDepthPng(png, c, "f/d.png"); }); };
  EXPECT_NE(error("").find("f/d.png: the file is empty"), std::string::npos);
  EXPECT_NE(error("hello, not a png at all, no no no").find("not a PNG"), std::string::npos);
  EXPECT_NE(error(Encode(cv::Mat1w::zeros(6, 8))).find("zero"), std::string::npos);
  EXPECT_NE(error(Encode(cv::Mat1w(7, 8, uint16_t{5}))).find("differs from the camera's 8x6"),
            std::string::npos);
  EXPECT_NE(error(Encode(cv::Mat1b(6, 8, uint8_t{5}))).find("16-bit"), std::string::npos);
  EXPECT_NE(error(Encode(cv::Mat3w(6, 8, cv::Vec3w(1, 2, 3)))).find("16-bit"), std::string::npos);
  // Truncated at every length: an InputError naming the file each time, never a crash.
  cv::Mat1w big(6, 8);
  cv::randu(big, 1, 60000);
  const std::string png = Encode(big);
  for (size_t n = 0; n + 1 < png.size(); n += 3) {
    EXPECT_NE(error(png.substr(0, n)).find("f/d.png"), std::string::npos) << n;
  }
}

TEST(FrameFolderTest, MissingOrBrokenFilesNameTheFile) {
  const fs::path d = TempDir("missing");
  EXPECT_NE(ErrorOf([&] { ReadFrameFolder(d); }).find((d / "camera.json").string()),
            std::string::npos);
  WriteFileAtomic(d / "camera.json", CameraJson(SmallFrame().frame.K, Pose::Identity()));
  EXPECT_NE(ErrorOf([&] { ReadFrameFolder(d); }).find((d / "depth.png").string()),
            std::string::npos);
  WriteFileAtomic(d / "depth.png", "");
  EXPECT_NE(ErrorOf([&] { ReadPosedFrame(d / "depth.png", d / "camera.json"); }).find("empty"),
            std::string::npos);
  WriteFrameFolder(d, SmallFrame());
  WriteFileAtomic(d / "color.png", Encode(cv::Mat3b(4, 4, cv::Vec3b(1, 2, 3))));
  EXPECT_NE(ErrorOf([&] { ReadFrameFolder(d); }).find("color.png: is 4x4 but the camera's"),
            std::string::npos);
  WriteFileAtomic(d / "color.png", "not a png");
  EXPECT_NE(ErrorOf([&] { ReadFrameFolder(d); }).find("color.png: cannot decode"),
            std::string::npos);
}

}  // namespace
}  // namespace kittwin::frame_format
