#include "bench/cell_from_scene.h"

#include "bench/calibration_file.h"
#include "common/error.h"
#include "robot/gripper_kinematics.h"
#ifdef KITTWIN_HAVE_REAL
#include "real/real_config.h"
#endif

namespace kittwin::bench {

task::CellDescription CellFromScene(const scene::Scene& s) {
  task::CellDescription c;
  c.X_WR = s.X_WR;
  c.table_size_m = s.table.size_m;
  c.X_WT = s.table.X_WT;
  c.parts_area = {s.parts_area.min_xy, s.parts_area.max_xy};
  c.box_area = {s.box_area.min_xy, s.box_area.max_xy};
  for (const auto& v : s.views) c.views[v.name] = v.X_WC;
  c.X_FC = s.camera.X_FC;
  c.X_FT = robot::ToolPointInFlange();
  c.K = s.camera.K;
  if (!s.camera.calibration_file.empty()) {  // the task's camera is the calibrated one
    const CameraCalibration cal =
        ReadCalibration(s.camera.calibration_file, s, "camera.calibration_file");
    c.X_FC = cal.X_FC;
    c.K = cal.K;
  }
  c.expected_gap_m = s.box.clearance_m / 2;
  c.arm_urdf = s.arm_urdf;
  c.gripper_urdf = s.gripper_urdf;
  c.vision = s.vision;
  c.strategy = s.strategy;
  c.planning = s.planning;
#ifdef KITTWIN_HAVE_REAL
  if (s.backend == "real") {  // plans the real backend takes: its caps, as the plan is timed
    const real::RealCellConfig r = real::ParseRealCellConfig(s.hardware);
    c.max_joint_speed_rad_s = r.arm.limits.max_joint_speed_rad_s * r.arm.time_scale;
    c.max_flange_speed_m_s = r.arm.limits.max_tcp_speed_m_s * r.arm.time_scale;
    c.flange_box_B = {r.arm.limits.workspace_min_m, r.arm.limits.workspace_max_m};
  }
#endif
  return c;
}

void ApplyOverrides(scene::Scene& scene, const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    const auto dot = s.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
      throw InputError("option --set: value '" + s + "' must be section.key=value");
    }
    const std::string section = s.substr(0, dot);
    const std::string key = s.substr(dot + 1, eq - dot - 1);
    const std::string value = s.substr(eq + 1);
    ParamSet* p = section == "strategy"   ? &scene.strategy
                  : section == "vision"   ? &scene.vision
                  : section == "planning" ? &scene.planning
                  : section == "physics"  ? &scene.physics
                                          : nullptr;
    if (!p) {
      throw InputError("option --set: section '" + section +
                       "' must be strategy, vision, planning or physics");
    }
    p->Set(key, value, "--set");
  }
}

}  // namespace kittwin::bench
