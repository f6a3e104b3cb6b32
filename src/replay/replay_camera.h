// hw::RgbdCamera that replays recorded frames in the format `kittwin render` writes: a directory
// holding depth.png (16-bit, mm, 0 = no data), camera.json ({"width", "height", "fx", "fy", "cx",
// "cy", "depth_unit_m", "X_WC": 16 numbers row-major}) and optionally color.png, either directly
// or in numbered subfolders DIR/0000, DIR/0001, ... (replayed in name order). The constructor and
// ReadRecordedFrame throw InputError naming the file and the problem; Capture() past the last
// frame throws RuntimeFailure unless loop is set.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "common/depth_frame.h"
#include "hw/rgbd_camera.h"

namespace kittwin::replay {

/// One recorded frame: depth (+ colour if color.png exists) and the recorded camera pose.
struct RecordedFrame {
  DepthFrame frame;
  std::optional<Pose> X_WC;  // from camera.json when present
};

/// Reads DIR/depth.png + DIR/camera.json (+ DIR/color.png). Throws InputError.
RecordedFrame ReadRecordedFrame(const std::filesystem::path& dir);

/// The frame folders of a recording: DIR itself if it holds depth.png, else its subfolders that
/// do, sorted by name. Throws InputError if there are none.
std::vector<std::filesystem::path> ListRecordedFrames(const std::filesystem::path& dir);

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
