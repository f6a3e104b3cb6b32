// The looks of the task: the overviews, the close look above an object (looked at again with the
// hand turned a quarter turn where the arm's own links hide it), the look again after a release,
// the close look above its hole and the closed loop's check. The camera's pose in W is the
// flange's times X_FC; blobs within search_radius_m of where they were expected count.
#pragma once

#include <string>

#include "common/params.h"

namespace kittwin::task {

struct LookParams {
  double close_look_height_m = 0.66;  // camera above the table top for close looks
  double overview_height_m = 0.95;    // camera above the table top when no view is named
  double search_radius_m = 0.04;      // a close look accepts the blob nearest the expected point
  int max_relooks = 0;      // close look found nothing: look again with the hand turned 90 degrees
  bool robust_icp = false;  // ICP with a sweep of starts instead of none
  std::string parts_view = "parts_overview";
  std::string box_view = "box_overview";
  /// Declared keys: the field names. `improved`: robust ICP, two re-looks.
  static LookParams Read(const ParamSet& p, bool improved);
};

}  // namespace kittwin::task
