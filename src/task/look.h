// The looks of the task: the overviews, the close look above an object (looked at again with the
// hand turned a quarter turn where the arm's own links hide it), the look again after a release,
// the close look above its hole and the closed loop's check. The camera's pose in W is the
// flange's times X_FC; blobs within search_radius_m of where they were expected count.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/params.h"
#include "task/moves.h"
#include "task/task_ports.h"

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

class Looks {
 public:
  enum class Feature { kObject, kHole };

  Looks(const TaskPorts& ports, Moves& moves, const LookParams& p);

  /// The parts' and the box's overviews (a named view, else above the area's centre) into the
  /// report's objects and holes; a failed move leaves them empty and `setup` says where.
  void Overviews(TaskReport& report, AttemptReport& setup);
  /// The close look above the object's overview centroid, looked at again turned a quarter turn
  /// either way (max_relooks) where nothing is seen; nullopt when the attempt ended (a failed
  /// move, or kNotSeen). *X_look: the flange pose of the last look.
  std::optional<Blob> AtObject(int obj, AttemptReport& a, double look_yaw, Pose* X_look);
  /// Moves the camera to X_WF (stage `stage`) and takes the feature nearest `near` (within
  /// search_radius_m) of the frame `step` into *seen. False when the move failed.
  bool From(const Pose& X_WF, const std::string& stage, const std::string& step, Feature feature,
            const Eigen::Vector2d& near, AttemptReport& a, std::optional<Blob>* seen);
  /// The flange pose of a close look: the camera close_look_height_m over the table above xy.
  Pose Above(const Eigen::Vector2d& xy, double yaw) const;
  /// The width (m) one pixel of a close look covers at height z_W: the camera's range to it over
  /// fx (the cell description's intrinsics).
  double PixelFootprint(double z_W) const;
  /// Rotation about W z taking the object's outline onto the hole's (robust_icp as set).
  double Rotation(const Blob& object, const Blob& hole) const;

 private:
  PosedFrame Capture(const std::string& step);
  std::optional<Blob> Nearest(const std::vector<Blob>& blobs, const Eigen::Vector2d& p) const;
  std::optional<PosedFrame> Overview(const std::string& view, const AreaXY& area,
                                     const std::string& step, AttemptReport* a);

  const TaskPorts& ports_;
  Moves& moves_;
  const LookParams& p_;
};

}  // namespace kittwin::task
