#include "vision/debug_sink.h"

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/file_io.h"

namespace kittwin::vision {

DebugSink::DebugSink(std::filesystem::path dir) : dir_(std::move(dir)) { EnsureDirectory(dir_); }

void DebugSink::Save(const std::string& name, const cv::Mat& image) {
  std::vector<uchar> png;
  if (image.empty() || !cv::imencode(".png", image, png)) {
    throw RuntimeFailure("cannot encode debug picture " + name);
  }
  const auto path = dir_ / (name + ".png");
  WriteFileAtomic(path, std::string(png.begin(), png.end()));
  written_.push_back(path);
}

cv::Mat DebugSink::Base(ViewKind view) const {
  auto it = base_.find(view);
  return it == base_.end() ? cv::Mat() : it->second;
}

const std::vector<Detection>* DebugSink::Detections(ViewKind view) const {
  auto it = detections_.find(view);
  return it == detections_.end() ? nullptr : &it->second;
}

}  // namespace kittwin::vision
