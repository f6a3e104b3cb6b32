// The calibration file: what CalibrationYaml writes ReadCalibration reads back (to the printed
// precision), and a file that is missing, malformed or does not fit the scene is an InputError
// naming the file and the key.
#include "bench/calibration_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/error.h"
#include "scene/scene.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;

CameraCalibration Good(const scene::Scene& s) {
  CameraCalibration c;
  c.scene_name = s.name;
  c.K = s.camera.K;
  c.K.fx += 0.4;
  c.X_FC = s.camera.X_FC * PoseFromXyzRpy(0.001, -0.002, 0.0015, 0.01, -0.005, 0.002);
  c.reprojection_rms_px = 0.07;
  c.views_planned = 2;
  c.X_BF_used = {PoseFromXyzRpy(0.6, 0, 0.5, M_PI, 0, 0)};
  return c;
}

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("kittwin_calibration_file_test_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string Message(const fs::path& p, const scene::Scene& s) {
  try {
    ReadCalibration(p, s, "--calibration");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrationFile, WrittenFileReadsBack) {
  const scene::Scene s = scene::LoadScene("scenes/paper_cell.yaml");
  const CameraCalibration c = Good(s);
  const CameraCalibration r = ReadCalibration(Write("good.yaml", CalibrationYaml(c)), s, "k");
  EXPECT_NEAR(r.K.fx, c.K.fx, 1e-4);
  EXPECT_LT((r.X_FC.translation() - c.X_FC.translation()).norm(), 1e-6);
  EXPECT_LT(AngleBetween(r.X_FC.linear(), c.X_FC.linear()), 1e-5);
  ASSERT_EQ(r.X_BF_used.size(), 1u);
  EXPECT_EQ(r.scene_name, "paper_cell");
}

TEST(CalibrationFile, BadFilesNameTheirKey) {
  const scene::Scene s = scene::LoadScene("scenes/paper_cell.yaml");
  const std::string good = CalibrationYaml(Good(s));
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  const struct {
    const char* name;
    std::string text;
    std::vector<std::string> must_contain;
  } cases[] = {
      {"malformed", "image: [1, 2\n", {"malformed"}},
      {"width", edit("width_px: 640", "width_px: 320"), {"image.width_px", "320", "differs"}},
      {"height", edit("height_px: 480", "height_px: 240"), {"image.height_px", "240"}},
      {"fx", edit("fx_px: 583", "fx_px: 1583"), {"intrinsics.fx_px", "1583"}},
      {"mount", edit("xyz_m: [0.001", "xyz_m: [0.301"), {"mount.xyz_m", "50 mm"}},
      {"unknown", edit("views_planned", "view_planned"), {"view_planned"}},
      {"no_mount", edit("mount:", "mounting:"), {"mount"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path p = Write(std::string(c.name) + ".yaml", c.text);
    const std::string m = Message(p, s);
    ASSERT_FALSE(m.empty());
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    for (const auto& f : c.must_contain) EXPECT_NE(m.find(f), std::string::npos) << m;
  }
  const std::string missing = Message("/nonexistent/calibration.yaml", s);
  EXPECT_NE(missing.find("--calibration"), std::string::npos) << missing;
  EXPECT_NE(missing.find("/nonexistent/calibration.yaml"), std::string::npos) << missing;
}

}  // namespace
}  // namespace kittwin::bench
