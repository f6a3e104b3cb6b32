// hw::RgbdCamera for a Primesense Carmine (or any OpenNI2 device) and for recorded .oni files:
// depth width x height at fps in PIXEL_FORMAT_DEPTH_1_MM (uint16 mm, 0 = no data), optional RGB888
// colour of the same size, device timestamps (us). Intrinsics from the device's fields of view as
// OpenNI2 itself converts: fx = w / (2 tan(hfov / 2)), cx = w / 2 (likewise y); when the device or
// recording reports none, from OpenniConfig::fov_deg. Open() throws RuntimeFailure with OpenNI's
// extended error (no device, driver missing, bad .oni path, mode not supported, no field of view);
// Capture() throws RuntimeFailure when no frame comes within frame_timeout_s.
//
// .oni playback: the file's own mode is used (width/height/fps are ignored), at recorded speed;
// DEPTH_100_UM recordings are converted to mm. Without oni_repeat, the Capture() after the last
// frame throws RuntimeFailure "end of the recording"; with it, playback loops and timestamps keep
// increasing (each loop is shifted to follow the previous one by one frame period).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "hw/rgbd_camera.h"

namespace kittwin::real {

struct OpenniConfig {
  std::string device = "any";  // "any" = the first device found, else a device URI or .oni path
  int width = 640;
  int height = 480;
  int fps = 30;
  bool colour = true;
  bool registration = false;  // depth-to-colour registration (then colour and depth align)
  double frame_timeout_s = 2.0;
  bool oni_repeat = false;  // .oni playback: loop at the end instead of failing
  // Horizontal, vertical field of view (deg), used only when the device or .oni reports none
  // (a Carmine and its recordings do; OpenNI's Dummy device and some drivers do not). {0, 0} =
  // not set: then such a device makes Open() fail.
  std::array<double, 2> fov_deg = {0.0, 0.0};
};

class OpenniCamera : public hw::RgbdCamera {
 public:
  explicit OpenniCamera(OpenniConfig config);
  ~OpenniCamera() override;
  OpenniCamera(const OpenniCamera&) = delete;
  OpenniCamera& operator=(const OpenniCamera&) = delete;

  /// Initialises OpenNI2, opens the device or file and starts the streams.
  void Open();
  void Close();
  bool is_open() const;
  /// True when playing a recorded .oni file.
  bool is_file() const;
  const OpenniConfig& config() const { return config_; }

 protected:
  CameraIntrinsics DoIntrinsics() override;
  DepthFrame DoCapture() override;

 private:
  struct Impl;
  OpenniConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kittwin::real
