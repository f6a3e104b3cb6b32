// The pictures of one iteration, PNG files under run_dir/picture_dir: with `every`, each frame
// the task looked at with what the vision found on it (NNN_<step>.png); the two overviews with
// the task's own matches (overviews_matches.png); the box at the end (placed_box.png). None when
// picture_dir is empty. A picture that cannot be written is left out; rendering errors are thrown.
#pragma once

#include <filesystem>
#include <functional>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "render/renderer.h"
#include "task/kitting_task.h"
#include "task/vision_perception.h"
#include "vision/debug_draw.h"
#include "vision/pipeline.h"

namespace kittwin::bench {

/// A frame's colour image as BGR, or its depth as a grey picture when it has no colour.
cv::Mat ColourBgr(const DepthFrame& f);
/// A rendered view's colour as BGR.
cv::Mat ViewBgr(const render::RenderedView& v);
/// Writes `bgr` as a PNG at `path` (WriteFileAtomic). A picture is an extra: one that cannot be
/// written (a full disk) is named in a warning, leaves no partial file, and false is returned.
bool SavePng(const std::filesystem::path& path, const cv::Mat& bgr);

/// The task's matches as the overviews' picture draws them: for each object given a hole
/// (TaskReport::matches), the pair of their blob ids, in object order. Nothing is matched again.
vision::MatchResult DecidedMatches(const task::TaskReport& overviews);

/// The overviews' picture: the parts' frame left, the box's right, each of the task's pairs
/// (DecidedMatches) outlined and numbered, in the right or wrong style by `verdict` of the pair's
/// blobs (unknown when unset). `detection_of` gives the detection behind a blob.
using BlobVerdict = std::function<vision::MatchVerdict(const task::Blob&, const task::Blob&)>;
cv::Mat OverviewsMatchesPicture(
    const cv::Mat& parts_bgr, const cv::Mat& box_bgr, const task::TaskReport& overviews,
    const std::function<const vision::Detection&(const task::Blob&)>& detection_of,
    const BlobVerdict& verdict);

class IterationPictures : public task::TaskObserver {
 public:
  /// `vision` (the task's own, so the pictures show what it saw and decided) must outlive this.
  IterationPictures(const task::VisionPerception& vision, std::filesystem::path run_dir,
                    std::filesystem::path picture_dir, bool every);

  void OnFrame(const std::string& step, const PosedFrame& f) override;
  /// The overviews with the task's matches (OverviewsMatchesPicture).
  void OnMatched(const task::TaskReport& overviews) override;
  /// The box as the overview camera saw it, rendered from `meshes` (the cell without the arm:
  /// the arm ends the task above the box, at or around the overview camera's pose).
  void SavePlacedBox(render::Renderer& renderer, const std::vector<render::PosedMesh>& meshes);

  /// The pictures written, relative to run_dir, in the order they were written.
  const std::vector<std::string>& written() const { return written_; }

  /// Whether a pair the task matched is right (the benchmark knows where the parts are; the
  /// task does not). Unset: every pair is drawn as unknown.
  BlobVerdict verdict;

 private:
  void Save(const cv::Mat& bgr, const std::string& name);
  void SaveDetections(const std::string& step, const PosedFrame& f);

  const task::VisionPerception& vision_;
  std::filesystem::path run_dir_, picture_dir_;
  bool every_;
  std::optional<PosedFrame> parts_frame_, box_frame_;
  int frame_count_ = 0;
  std::vector<std::string> written_;
};

}  // namespace kittwin::bench
