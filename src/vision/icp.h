// Stage 7: rotation of a hole relative to its part by 2D ICP between artificial point clouds made
// from the two outlines (paper 3.2: the part's and the hole's clouds share no surface, their
// contours do). Source = the object's contour_W, target = the hole's, both resampled every
// sample_step_m along the outline and centred on their centroids (each was seen from a view
// centred above it, as in the paper). Nearest points are exact, on the target's segments.
//   paper:  point-to-point ICP (closed-form 2D Kabsch step) from one start at angle 0, so it
//           can lock into a local minimum;
//   robust: the object's outline is first grown by grow_m (the clearance per side the box gives,
//           so it has the hole's shape rather than a smaller one), then a sweep of the fit error
//           over angle, point-to-line ICP (Gauss-Newton on the same error: the same minima in a
//           few iterations) from the best minima and from the PCA axes, keeping the lowest error
//           (ties: the smallest rotation).
// robust, with holes on both sides (Detection::inner_W: a part's through-hole, its pocket's pin):
//           their outlines join the fit, the object's shrunk by grow_m, every point alike, so an
//           outer outline that fits at several turns (a hexagon) is told apart by its hole.
// Both modes flag an outline whose fit error is flat in angle (spread below symmetric_tol_m) as
// symmetric and return angle 0: a round part must not make the arm spin.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/params.h"

namespace kittwin::vision {

enum class IcpMode { kPaper, kRobust };
const char* ToString(IcpMode mode);
IcpMode ParseIcpMode(const std::string& text);  // "paper" / "robust"; InputError otherwise

struct IcpResult {
  double angle_rad = 0;  // rotation about W z taking the object's outline onto the hole's
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();  // residual shift after centring, m
  double rms_m = 0;       // fit error: RMS nearest-point distance at the result, m
  double spread_m = 0;    // max - min RMS over the angle sweep, m
  bool symmetric = false;
  int iterations = 0;     // of the winning run
  int starts = 0;
  int inner_points = 0;   // the object's hole samples in the fit (robust, holes on both sides)
  std::vector<Eigen::Vector2d> source, target;  // the centred clouds (for the pictures)
};

class Icp {
 public:
  struct Params {
    int max_iterations = 60;
    double tolerance_rad = 1e-6;   // paper: stop when an iteration turns less than this
    double line_tolerance_rad = 1e-5;  // robust (point-to-line): stop when an iteration turns
    double line_tolerance_m = 1e-5;    // less than this and moves less than this
    double sample_step_m = 0.001;
    int sweep_steps = 72;          // angles tried by the robust sweep and the symmetry test
    int robust_starts = 4;         // sweep minima refined by robust mode
    double symmetric_tol_m = 0.0003;
    double grow_m = 0.00225;       // robust mode: the object's outline grown by this first
    /// Declared keys: icp_max_iterations, icp_tolerance_rad, icp_line_tolerance_rad,
    /// icp_line_tolerance_m, icp_sample_step_m, icp_sweep_steps, icp_robust_starts,
    /// icp_symmetric_tol_m, icp_grow_m.
    static Params Read(const ParamSet& p);
  };

  Icp() = default;
  explicit Icp(Params p) : p_(p) {}
  /// Outlines as W xy polygons (m). Fewer than 3 points each: a zero result with rms = inf.
  /// object_inner / hole_inner: the outlines' holes (W xy polygons), used in robust mode when
  /// both are given.
  IcpResult Align(const std::vector<Eigen::Vector2d>& object_W,
                  const std::vector<Eigen::Vector2d>& hole_W, IcpMode mode,
                  const std::vector<std::vector<Eigen::Vector2d>>& object_inner = {},
                  const std::vector<std::vector<Eigen::Vector2d>>& hole_inner = {}) const;

 private:
  Params p_;
};

/// A polygon grown outward by delta_m (round joins), traced on a raster of `cell_m`.
std::vector<Eigen::Vector2d> GrowOutline(const std::vector<Eigen::Vector2d>& polygon,
                                         double delta_m, double cell_m = 0.0004);

/// A polygon shrunk inward by delta_m (an erosion by the disc), traced on a raster of `cell_m`;
/// empty when nothing is left.
std::vector<Eigen::Vector2d> ShrinkOutline(const std::vector<Eigen::Vector2d>& polygon,
                                           double delta_m, double cell_m = 0.0004);

/// Points every `step` m along a closed polygon.
std::vector<Eigen::Vector2d> ResampleClosed(const std::vector<Eigen::Vector2d>& polygon,
                                            double step);

}  // namespace kittwin::vision
