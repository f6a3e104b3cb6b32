#include "bench/calibrate_run.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "bench/cell_from_scene.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/units.h"
#include "scene/layout.h"
#include "sim/calibration_plate.h"
#include "sim/cell_errors.h"
#include "sim/sim_camera.h"
#include "sim/sim_cell.h"
#include "task/planning_motion.h"

namespace kittwin::bench {
namespace fs = std::filesystem;
namespace {


CameraCalibration FileContents(const scene::Scene& scene, const task::CalibrationRun& run) {
  const vision::BoardCalibration& r = run.result;
  CameraCalibration c;
  c.scene_name = scene.name;
  c.K = r.K;
  c.X_FC = r.X_FC;
  c.reprojection_rms_px = r.reprojection_rms_px;
  c.hand_eye_rms_mm = r.hand_eye_rms_m * 1e3;
  c.hand_eye_rms_deg = r.hand_eye_rms_rad / kDeg;
  c.views_planned = static_cast<int>(run.X_WC_planned.size());
  for (int k : r.used) c.X_BF_used.push_back(run.views[k].X_BF);
  return c;
}

std::string Report(const scene::Scene& scene, uint64_t seed, const task::CalibrationRun& run,
                   const CameraCalibration& c, const std::optional<CameraTruth>& truth) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  s << "# Camera calibration: " << scene.name << " (seed " << seed << ")\n\n"
    << "Views planned " << run.X_WC_planned.size() << ", the whole board seen in "
    << run.views.size() << " (no plan " << run.plan_failures << ", arm stopped "
    << run.arm_failures << ", board not wholly seen " << run.not_found << "), used by the fit "
    << run.result.used.size() << " (a view over 3x the median reprojection error is left out).\n\n"
    << "| residual | value |\n|---|---|\n"
    << "| reprojection RMS | " << c.reprojection_rms_px << " px |\n"
    << "| hand-eye consistency (plate in the base, RMS over views) | " << c.hand_eye_rms_mm
    << " mm, " << c.hand_eye_rms_deg << " deg |\n\n"
    << "Intrinsics fx " << c.K.fx << ", fy " << c.K.fy << ", cx " << c.K.cx << ", cy " << c.K.cy
    << " px; mount X_FC xyz " << c.X_FC.translation().transpose() * 1e3 << " mm, rpy "
    << RpyFromRotation(c.X_FC.linear()).transpose() / kDeg << " deg.\n";
  if (truth) {
    const Pose& T = truth->X_FC;
    s << "\n## Against the twin's truth\n\n"
      << "| | recovered | true | error |\n|---|---|---|---|\n"
      << "| mount position (mm) | " << c.X_FC.translation().transpose() * 1e3 << " | "
      << T.translation().transpose() * 1e3 << " | "
      << (c.X_FC.translation() - T.translation()).norm() * 1e3 << " |\n"
      << "| mount rotation (deg) | | | " << AngleBetween(c.X_FC.linear(), T.linear()) / kDeg
      << " |\n"
      << "| nominal mount's error | | | " << (scene.camera.X_FC.translation() - T.translation()).norm() * 1e3
      << " mm, " << AngleBetween(scene.camera.X_FC.linear(), T.linear()) / kDeg << " deg |\n"
      << "| fx, fy (px) | " << c.K.fx << ", " << c.K.fy << " | " << truth->K.fx << ", "
      << truth->K.fy << " | " << c.K.fx - truth->K.fx << ", " << c.K.fy - truth->K.fy << " |\n"
      << "| cx, cy (px) | " << c.K.cx << ", " << c.K.cy << " | " << truth->K.cx << ", "
      << truth->K.cy << " | " << c.K.cx - truth->K.cx << ", " << c.K.cy - truth->K.cy << " |\n";
  }
  s << "\nboard.png: the first view used, its corners drawn.\n";
  return s.str();
}

}  // namespace

task::CalibrationPlan CalibrationPlanFromScene(const scene::Scene& scene) {
  const scene::CalibrationSpec& c = scene.calibration;
  if (!c.present)
    throw InputError(scene.file.string() + ": calibration: the section is missing (the plate "
                     "and the views: docs/hardware.md, Calibrating the camera)");
  task::CalibrationPlan p;
  p.board = {c.plate.cols, c.plate.rows, c.plate.square_m};
  p.X_WP = PoseFromXyzRpy(c.plate.centre_xy.x(), c.plate.centre_xy.y(),
                          scene.table_top_z() + c.plate.thickness_m, 0, 0, c.plate.yaw_rad);
  p.poses = c.poses;
  p.height_min_m = c.height_min_m;
  p.height_max_m = c.height_max_m;
  p.tilt_max_rad = c.tilt_max_rad;
  return p;
}

CameraCalibration CalibrateAndWrite(const scene::Scene& scene, const task::TaskHardware& hw,
                                    uint64_t seed, const fs::path& out,
                                    const std::optional<CameraTruth>& truth) {
  const task::CalibrationPlan plan = CalibrationPlanFromScene(scene);
  scene::Scene nominal = scene;
  nominal.camera.calibration_file.clear();  // aim with the nominal mount
  const task::CellDescription desc = CellFromScene(nominal);
  task::PlanningMotion motion(desc);
  const task::CalibrationRun run = task::RunCalibration(plan, desc, *hw.arm, *hw.camera, hw.clock,
                                                        motion, Rng(seed).Derive("calibration"));
  if (!run.result.ok)
    throw RuntimeFailure("calibration: " + run.result.message + " (" +
                         std::to_string(run.plan_failures) + " views not planned, " +
                         std::to_string(run.not_found) + " without the whole board)");
  const CameraCalibration c = FileContents(scene, run);
  EnsureDirectory(out);
  WriteFileAtomic(out / "calibration.yaml", CalibrationYaml(c));
  WriteFileAtomic(out / "report.md", Report(scene, seed, run, c, truth));
  vision::WriteBoardPicture(run.first_frame, plan.board, run.views.front().corners_px,
                            (out / "board.png").string());
  return c;
}

CameraCalibration CalibrateInTwin(const scene::Scene& scene, uint64_t seed, const fs::path& out) {
  const sim::CalibrationPlate plate(scene);
  Rng layout_rng = Rng::ForIteration(seed, 0).Derive("layout");
  const scene::Layout layout = scene::SampleLayout(scene, layout_rng);
  sim::SimCell cell(scene, layout);
  CameraTruth truth{sim::TrueCameraMount(scene, seed), scene.camera.K};
  scene::CameraSpec true_camera = scene.camera;
  true_camera.X_FC = truth.X_FC;
  sim::SimCameraOptions options;
  options.extra_meshes = plate.Meshes();
  sim::SimCamera camera(cell.world(), true_camera, Rng(seed).Derive("calibration.sensor"),
                        options, &cell.clock());
  const task::TaskHardware hw{&cell.arm(), &cell.gripper(), &camera, &cell.clock()};
  return CalibrateAndWrite(scene, hw, seed, out, truth);
}

}  // namespace kittwin::bench
