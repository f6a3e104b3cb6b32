// Where the pipeline leaves its pictures (the paper's Figures 4-10) when asked: PNG files in one
// directory, named <view>_<n>_<what>.png, matches.png, pca.png, icp_<object>_<hole>.png. The
// sink also remembers each view's base picture so later stages can draw on it. Throws
// RuntimeFailure when a file cannot be written, InputError when the directory cannot be made.
#pragma once

#include <filesystem>
#include <map>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "vision/detection.h"

namespace kittwin::vision {

class DebugSink {
 public:
  explicit DebugSink(std::filesystem::path dir);
  /// Writes dir/name.png (8-bit grey or BGR).
  void Save(const std::string& name, const cv::Mat& image);
  const std::vector<std::filesystem::path>& written() const { return written_; }
  const std::filesystem::path& dir() const { return dir_; }

  void SetBase(ViewKind view, const cv::Mat& bgr) { base_[view] = bgr.clone(); }
  /// The view's base picture (grey depth), or an empty Mat.
  cv::Mat Base(ViewKind view) const;
  void SetDetections(ViewKind view, const std::vector<Detection>& d) { detections_[view] = d; }
  const std::vector<Detection>* Detections(ViewKind view) const;

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> written_;
  std::map<ViewKind, cv::Mat> base_;
  std::map<ViewKind, std::vector<Detection>> detections_;
};

}  // namespace kittwin::vision
