#include "task/grasp.h"

#include "common/error.h"

namespace kittwin::task {

GraspParams GraspParams::Read(const ParamSet& p, bool improved) {
  GraspParams s;
  if (improved) {
    s.regrasp_until_settled = true;
    s.max_grasps = 4;
    s.grasp_drift_fraction = 0.5;
    s.max_grasp_raise_m = 0.012;
  }
  s.regrasp_until_settled = p.Bool("regrasp_until_settled", s.regrasp_until_settled);
  s.regrasp_threshold_m = p.Double("regrasp_threshold_m", s.regrasp_threshold_m, 0.0, 0.05);
  s.max_grasps = p.Int("max_grasps", s.max_grasps, 1, 10);
  s.grasp_drift_fraction = p.Double("grasp_drift_fraction", s.grasp_drift_fraction, 0.0, 1.0);
  s.max_grasp_raise_m = p.Double("max_grasp_raise_m", s.max_grasp_raise_m, 0.0, 0.05);
  s.raised_grasp_hold_m = p.Double("raised_grasp_hold_m", s.raised_grasp_hold_m, 0.0, 0.1);
  if (!s.regrasp_until_settled && p.Has("max_grasps") && s.max_grasps != 2) {
    // Without the improvement the paper's two grasps are the rule: max_grasps only bounds the loop.
    throw InputError(p.context() + ": key 'max_grasps' needs regrasp_until_settled: true");
  }
  return s;
}

}  // namespace kittwin::task
