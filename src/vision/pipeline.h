// The vision pipeline facade (paper section 3): range filter -> Canny edges + dilation-erosion
// -> contours (cv::findContours, RETR_CCOMP) -> per-contour centroid, metric area, Hu moments,
// PCA and rejection rules -> Hu + area matching -> ICP rotation. It knows nothing of the
// simulator: input is a PosedFrame (uint16 mm depth, intrinsics, X_WC); outputs are in W (m).
// VisionParams::FromParamSet reads the scene's whole vision: section and throws InputError on
// an unknown key or a bad value. Expected outcomes (nothing found) are empty results.
// A pipeline given a FrameDump (the program hands one in for KITTWIN_VISION_DUMP_DIR) also writes
// every frame it sees to the dump's folder, to replay a frame seen inside the task with
// `kittwin vision`.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include "common/depth_frame.h"
#include "common/params.h"
#include "vision/contour_analysis.h"
#include "vision/contour_finder.h"
#include "vision/debug_sink.h"
#include "vision/detection.h"
#include "vision/edge_detector.h"
#include "vision/icp.h"
#include "vision/matcher.h"
#include "vision/pca.h"
#include "vision/range_filter.h"

namespace kittwin::vision {

struct VisionParams {
  RangeFilter::Params range;
  EdgeDetector::Params edges;
  ContourFinder::Params contours;
  ContourAnalysis::Params analysis;
  Pca::Params pca;
  Matcher::Params matcher;
  Icp::Params icp;
  MatchMode match_mode = MatchMode::kGlobal;  // key match_mode: paper | global
  IcpMode icp_mode = IcpMode::kRobust;        // key icp_mode: paper | robust
  /// Reads every stage's keys from the vision: section, then RejectUnknown().
  static VisionParams FromParamSet(const ParamSet& section);
};

struct DetectionResult {
  std::vector<Detection> detections;
  std::vector<Rejection> rejected;
  double first_range_m = 0;  // the range filter's first object
  int kept_pixels = 0;

  /// The detections of one view.
  std::vector<Detection> Of(ViewKind view) const;
};

/// Why a frame can show nothing, or "" when it might: every pixel without data (0) or at the
/// sensor's maximum (65535, beyond range), or a camera whose axis does not point down at the
/// table plane (z up in W). For messages when a view found no objects or holes.
std::string WhyFrameShowsNothing(const PosedFrame& frame);

/// A folder that keeps every frame Detect sees, DIR/NNNN_<view>/ (depth.png, camera.json,
/// detections.txt), and every ICP drawn, DIR/icp_NNNN_<object>_<hole>.png, numbered in the
/// order they come (from any thread). Throws, as DebugSink and frame_format::WriteFrameFolder do, when a file
/// cannot be written.
class FrameDump {
 public:
  explicit FrameDump(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void Frame(const PosedFrame& frame, const std::vector<ViewKind>& views,
             const DetectionResult& r);
  void Icp(const Detection& object, const Detection& hole, const IcpResult& r);
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::atomic<int> frames_{0}, icps_{0};
};

class Pipeline {
 public:
  Pipeline() = default;
  /// `dump`: where this pipeline leaves every frame it sees and every ICP it draws (null:
  /// nowhere). Pipelines that share a dump number into it in the order they come.
  explicit Pipeline(VisionParams p, std::shared_ptr<FrameDump> dump = nullptr);

  /// Detections of one view in one frame; ids from first_id. InputError if the frame's depth
  /// does not have width*height pixels.
  DetectionResult Detect(const PosedFrame& frame, ViewKind view, DebugSink* debug = nullptr,
                         int first_id = 0) const;
  /// Objects and holes of one frame (the edges are computed once); holes' ids follow the
  /// objects'.
  DetectionResult DetectBoth(const PosedFrame& frame, DebugSink* debug = nullptr) const;

  /// Matches objects to holes (ids from the detections) with the cost of every pair.
  MatchResult Match(const std::vector<Detection>& objects, const std::vector<Detection>& holes,
                    MatchMode mode, DebugSink* debug = nullptr) const;

  /// Principal axis of a detection's outline in the table plane.
  Axis PrincipalAxis(const Detection& d) const;

  /// Rotation of `hole` relative to `object` (about W z) by ICP on their outlines (robust mode:
  /// with their holes where both have some, Icp::Align).
  IcpResult HoleRotation(const Detection& object, const Detection& hole, IcpMode mode,
                         DebugSink* debug = nullptr) const;
  /// HoleRotation of every (object, hole) pair, the pairs spread over OpenCV's threads (ICP
  /// keeps its scratch per thread; each pair's result is the same as alone). The pictures are
  /// drawn afterwards, in pair order.
  std::vector<IcpResult> HoleRotations(
      const std::vector<std::pair<const Detection*, const Detection*>>& pairs, IcpMode mode,
      DebugSink* debug = nullptr) const;

  const VisionParams& params() const { return p_; }
  const std::shared_ptr<FrameDump>& frame_dump() const { return dump_; }

 private:
  // The pictures of one ICP (the debug sink's and the frame dump's).
  void DrawHoleRotation(const Detection& object, const Detection& hole, const IcpResult& r,
                        DebugSink* debug) const;
  DetectionResult DetectViews(const PosedFrame& frame, const std::vector<ViewKind>& views,
                              DebugSink* debug, int first_id) const;
  VisionParams p_;
  std::shared_ptr<FrameDump> dump_;
};

/// W xy of an outline.
std::vector<Eigen::Vector2d> PlanarOutline(const Detection& d);
/// W xy of an outline's holes (Detection::inner_W).
std::vector<std::vector<Eigen::Vector2d>> PlanarInner(const Detection& d);

}  // namespace kittwin::vision
