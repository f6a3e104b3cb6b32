// A depth camera over TCP, for the twin served as a controller (`kittwin serve`): camera.device
// "tcp:HOST:PORT". A request line "intrinsics\n" is answered "kittwin-intrinsics 1 W H fx fy cx
// cy\n" (no frame is taken); "capture\n" gives one frame: a header line
// "kittwin-frame 1 W H fx fy cx cy timestamp_us depth_bytes rgb_bytes\n" (decimal numbers)
// then the depth (uint16 little-endian, mm) and the colour (RGB8, may be 0 bytes). The codec is
// here (one owner); src/serve answers with it. Connect and transfer failures throw RuntimeFailure.
#pragma once

#include <optional>
#include <string>

#include "common/depth_frame.h"
#include "hw/rgbd_camera.h"
#include "real/tcp_socket.h"

namespace kittwin::real {

/// Host and port of "tcp:HOST:PORT"; nullopt if `device` is not of that form.
std::optional<std::pair<std::string, int>> ParseNetCameraDevice(const std::string& device);

/// Sends one frame as above; false if the peer is gone.
bool SendFrame(TcpSocket& socket, const DepthFrame& frame);
/// The answer to "intrinsics"; false if the peer is gone.
bool SendIntrinsics(TcpSocket& socket, const CameraIntrinsics& K);
/// Reads one frame as above within timeout_s; throws RuntimeFailure naming `what` otherwise.
DepthFrame ReceiveFrame(TcpSocket& socket, double timeout_s, const std::string& what);

class NetCamera : public hw::RgbdCamera {
 public:
  NetCamera(std::string host, int port, double timeout_s = 5.0);
  /// Connects and asks for the intrinsics (no frame is taken). Throws RuntimeFailure.
  void Open();

 protected:
  CameraIntrinsics DoIntrinsics() override { return K_; }
  DepthFrame DoCapture() override;

 private:
  std::string host_;
  int port_;
  double timeout_s_;
  TcpSocket socket_;
  CameraIntrinsics K_;
};

}  // namespace kittwin::real
