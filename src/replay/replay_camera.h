// hw::RgbdCamera that replays recorded frame folders (frame_format/frame_folder.h, the format
// `kittwin render` writes), either DIR itself or its numbered subfolders DIR/0000, DIR/0001, ...
// (replayed in name order). The constructor and Capture() throw InputError naming the file and
// the problem; Capture() past the last frame throws RuntimeFailure unless loop is set.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "common/depth_frame.h"
#include "hw/rgbd_camera.h"

namespace kittwin::replay {

class ReplayCamera : public hw::RgbdCamera {
 public:
  explicit ReplayCamera(const std::filesystem::path& dir, bool loop = false);

  size_t size() const { return frames_.size(); }
  /// Index of the next frame Capture() returns.
  size_t next_index() const { return next_; }
  /// The recorded X_WC of the frame Capture() returned last (nullopt before or if absent).
  std::optional<Pose> last_X_WC() const { return last_X_WC_; }

 protected:
  CameraIntrinsics DoIntrinsics() override { return K_; }
  DepthFrame DoCapture() override;

 private:
  std::vector<std::filesystem::path> frames_;
  bool loop_;
  size_t next_ = 0;
  CameraIntrinsics K_;
  std::optional<Pose> last_X_WC_;
};

}  // namespace kittwin::replay
