#include "replay/replay_camera.h"

#include "common/error.h"
#include "frame_format/frame_folder.h"

namespace kittwin::replay {

ReplayCamera::ReplayCamera(const std::filesystem::path& dir, bool loop)
    : frames_(frame_format::ListFrameFolders(dir)), loop_(loop) {
  K_ = frame_format::ReadFrameFolder(frames_.front()).frame.K;
}

DepthFrame ReplayCamera::DoCapture() {
  if (next_ >= frames_.size()) {
    if (!loop_) {
      throw RuntimeFailure("replay camera: all " + std::to_string(frames_.size()) +
                           " recorded frames have been played");
    }
    next_ = 0;
  }
  frame_format::RecordedFrame r = frame_format::ReadFrameFolder(frames_[next_]);
  if (r.frame.timestamp_us == 0) r.frame.timestamp_us = static_cast<int64_t>(next_) * 33333;
  ++next_;
  last_X_WC_ = r.X_WC;
  K_ = r.frame.K;
  return std::move(r.frame);
}

}  // namespace kittwin::replay
