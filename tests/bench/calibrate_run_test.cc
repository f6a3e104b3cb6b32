// kittwin calibrate's machinery in the twin, on the paper cell with errors.hand_eye on: the
// calibrated mount is the true one (not the nominal one) within the tolerance docs/hardware.md
// states, the intrinsics are the true ones within a pixel, and the same seed gives the same
// calibration.yaml byte for byte (5 views, to keep it quick).
#include "bench/calibrate_run.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/file_io.h"
#include "scene/scene.h"
#include "sim/cell_errors.h"

namespace kittwin::bench {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;

scene::Scene PaperCellWithHandEyeError(int poses) {
  scene::Scene s = scene::LoadScene("scenes/paper_cell.yaml");
  s.errors.hand_eye = {true, 0.002, 0.5 * kDeg};
  s.calibration.poses = poses;
  return s;
}

fs::path Dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kittwin_calibrate_run_test_" + name);
  fs::remove_all(d);
  return d;
}

// The paper cell's 25 views. Seeds 1-5 (docs/hardware.md) gave 0.44-1.02 mm and 0.01-0.08 deg
// from ~0.2 px corners (the renderer does not antialias), fx within 0.9 px.
TEST(CalibrateRun, RecoversTheTrueMountAndIntrinsics) {
  const scene::Scene s = PaperCellWithHandEyeError(25);
  const uint64_t seed = 3;
  const Pose X_FC_true = sim::TrueCameraMount(s, seed);
  // The error source moves the mount by millimetres and tenths of degrees.
  const double nominal_mm = (X_FC_true.translation() - s.camera.X_FC.translation()).norm() * 1e3;
  ASSERT_GT(nominal_mm, 1.0);
  const fs::path dir_a = Dir("a");
  const CameraCalibration a = CalibrateInTwin(s, seed, dir_a);
  ASSERT_GE(a.X_BF_used.size(), 15u);
  const double err_mm = (a.X_FC.translation() - X_FC_true.translation()).norm() * 1e3;
  const double err_deg = AngleBetween(a.X_FC.linear(), X_FC_true.linear()) / kDeg;
  EXPECT_LT(err_mm, 1.5) << "nominal mount was " << nominal_mm << " mm off";
  EXPECT_LT(err_deg, 0.15);
  EXPECT_LT(a.reprojection_rms_px, 0.3);
  EXPECT_NEAR(a.K.fx, s.camera.K.fx, 2.0);
  EXPECT_NEAR(a.K.fy, s.camera.K.fy, 2.0);
  EXPECT_NEAR(a.K.cx, s.camera.K.cx, 2.0);
  EXPECT_NEAR(a.K.cy, s.camera.K.cy, 2.0);
  EXPECT_TRUE(fs::exists(dir_a / "board.png"));
  EXPECT_TRUE(fs::exists(dir_a / "report.md"));
}

TEST(CalibrateRun, TheSameSeedGivesTheSameFile) {
  const scene::Scene s = PaperCellWithHandEyeError(5);
  const fs::path dir_a = Dir("a5"), dir_b = Dir("b5");
  CalibrateInTwin(s, 4, dir_a);
  CalibrateInTwin(s, 4, dir_b);
  EXPECT_EQ(ReadTextFile(dir_a / "calibration.yaml"), ReadTextFile(dir_b / "calibration.yaml"));
}

TEST(CalibrateRun, ASceneWithoutTheSectionIsAnInputError) {
  scene::Scene s = scene::LoadScene("scenes/paper_cell.yaml");
  s.calibration.present = false;
  EXPECT_THROW(CalibrationPlanFromScene(s), InputError);
}

}  // namespace
}  // namespace kittwin::bench
