// `kittwin calibrate` and `kittwin bench --calibration` refuse bad input with exit code 2 and a
// message naming the key: a table of broken variants of scenes/paper_cell.yaml (no plate
// section, a bad number of views, a bad board, a plate over the parts) and calibration files
// that are missing or do not match the scene.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_case.h"

namespace kittwin::testing {
namespace {

namespace fs = std::filesystem;

const std::string kBase = "scenes/paper_cell.yaml";

TEST(CmdCalibrate, BrokenScenesExitTwoNamingTheKey) {
  const fs::path dir = TempDir("calibrate");
  const struct {
    const char* name;
    std::vector<Edit> edits;
    std::vector<std::string> must_contain;
  } cases[] = {
      {"no_section", {{"calibration:\n", "calibration_off:\n"}}, {"calibration_off", "unknown key"}},
      {"no_plate", {{"  plate:\n", "  plates:\n"}}, {"calibration", "plate"}},
      {"poses_zero", {{"  poses: 25", "  poses: 0"}}, {"calibration.poses", "'0'"}},
      {"poses_text", {{"  poses: 25", "  poses: many"}}, {"calibration.poses", "many"}},
      {"even_even", {{"[9, 6]", "[8, 6]"}}, {"inner_corners", "one even and one odd"}},
      {"over_parts", {{"centre_m: [0.65, -0.025]", "centre_m: [0.60, -0.40]"}},
       {"plate.centre_m", "parts_area"}},
      {"off_table", {{"centre_m: [0.65, -0.025]", "centre_m: [1.30, -0.025]"}},
       {"plate.centre_m", "off the table"}},
      {"heights", {{"[0.35, 0.65]", "[0.65, 0.35]"}}, {"view_height_m", "min <= max"}},
      {"hand_eye_type", {{"    enabled: false\n    translation_mm", "    enabled: maybe\n    translation_mm"}},
       {"errors.hand_eye.enabled", "maybe"}},
      {"calibration_file_missing",
       {{"  baseline_m: 0.075", "  baseline_m: 0.075\n  calibration_file: /nonexistent/c.yaml"}},
       {"camera.calibration_file", "/nonexistent/c.yaml"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path scene = WriteScene(kBase, c.edits, dir, std::string(c.name) + ".yaml");
    const CliResult r = RunKittwin("calibrate --scene " + scene.string() + " --out " +
                                   (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& s : c.must_contain)
      EXPECT_NE(r.output.find(s), std::string::npos) << s << " not in: " << r.output;
  }
}

TEST(CmdCalibrate, BenchRefusesAMissingOrMismatchedCalibration) {
  const fs::path dir = TempDir("calibrate_bench");
  const std::string bench = "bench --scene " + kBase + " --iterations 1 --out " +
                            (dir / "run").string() + " --calibration ";
  CliResult r = RunKittwin(bench + (dir / "none.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--calibration"), std::string::npos) << r.output;
  std::ofstream(dir / "small.yaml")
      << "scene: paper_cell\nimage: {width_px: 320, height_px: 240}\n"
         "intrinsics: {fx_px: 583, fy_px: 579, cx_px: 160, cy_px: 120}\n"
         "mount: {xyz_m: [0, 0.095, 0.035], rpy_deg: [0, 0, 0]}\n"
         "residuals: {reprojection_rms_px: 0.2, hand_eye_rms_mm: 0.3, hand_eye_rms_deg: 0.1}\n"
         "views_planned: 0\nposes: []\n";
  r = RunKittwin(bench + (dir / "small.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("image.width_px"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace kittwin::testing
