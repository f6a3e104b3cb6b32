// The task's view of the vision pipeline (a port): objects and holes seen in one posed frame as
// outlines in W, the matching of objects to holes, the principal axis and the ICP rotation.
// VisionPerception (vision_perception.h) is the real one; tests use hand-written fakes.
// Metres, radians, frame W. Nothing found = empty results, never an exception.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/depth_frame.h"

namespace kittwin::task {

struct Blob {
  std::vector<Eigen::Vector2d> outline_W;  // closed outline in the table plane, W xy
  Eigen::Vector2d centroid_W = Eigen::Vector2d::Zero();
  double area_m2 = 0;
  double top_z_W = 0;   // height of the feature plane: the part's top, or the plate's top
  double step_m = 0;    // inside minus around: > 0 raised (a part), < 0 sunk (a pocket)
  int id = -1;          // the perception's id (for matching)
};

class Perception {
 public:
  virtual ~Perception() = default;
  virtual std::vector<Blob> Objects(const PosedFrame& frame) = 0;
  virtual std::vector<Blob> Holes(const PosedFrame& frame) = 0;
  /// Hole index (into `holes`) for each object, -1 when none; one-to-one.
  virtual std::vector<int> Match(const std::vector<Blob>& objects, const std::vector<Blob>& holes,
                                 bool global) = 0;
  /// Principal axis angle of the outline from W x, (-pi/2, pi/2]; nullopt for a round outline.
  virtual std::optional<double> PrincipalAngle(const Blob& blob) = 0;
  /// Rotation about W z taking the object's outline onto the hole's (0 for a symmetric one).
  virtual double HoleRotation(const Blob& object, const Blob& hole, bool robust) = 0;
};

}  // namespace kittwin::task
