#include "task/place.h"

#include <string>

#include "common/error.h"

namespace kittwin::task {

PlaceParams PlaceParams::Read(const ParamSet& p, bool improved, const HandParams& hand) {
  PlaceParams s;
  if (improved) {
    s.closed_loop_place = true;
    s.max_release_raise_m = 0.012;
    s.max_regrasp_raise_m = 0.012;
    s.release_past_placed = true;
    s.insert_depth_m = 0.005;
    s.max_place_corrections = 4;
  }
  s.closed_loop_place = p.Bool("closed_loop_place", s.closed_loop_place);
  s.max_place_corrections = p.Int("max_place_corrections", s.max_place_corrections, 0, 10);
  s.max_release_raise_m = p.Double("max_release_raise_m", s.max_release_raise_m, 0.0, 0.05);
  s.max_regrasp_raise_m = p.Double("max_regrasp_raise_m", s.max_regrasp_raise_m, 0.0, 0.05);
  s.release_past_placed = p.Bool("release_past_placed", s.release_past_placed);
  s.insert_depth_m = p.Double("insert_depth_m", s.insert_depth_m, 0.0, 0.05);
  s.seated_check = p.Bool("seated_check", s.seated_check);
  s.seated_margin_m = p.Double("seated_margin_m", s.seated_margin_m, 0.0, 0.05);
  s.place_tolerance_m = p.Double("place_tolerance_m", s.place_tolerance_m, 0.0, 0.05);
  s.place_angle_tolerance_rad =
      p.Double("place_angle_tolerance_rad", s.place_angle_tolerance_rad, 0.0, 1.0);
  s.release_gap_m = p.Double("release_gap_m", s.release_gap_m, -0.05, 0.1);
  if (s.insert_depth_m > 0 && s.insert_depth_m > hand.fingertip_clearance_m - 0.002 + 1e-12) {
    throw InputError(p.context() + ": key 'insert_depth_m' (" +
                     std::to_string(s.insert_depth_m * 1000) +
                     " mm) must leave the fingertips 2 mm over the plate: at most "
                     "fingertip_clearance_m - 2 mm");
  }
  return s;
}

}  // namespace kittwin::task
