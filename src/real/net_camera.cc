#include "real/net_camera.h"

#include <cstring>
#include <sstream>

#include "common/error.h"

namespace kittwin::real {
namespace {

constexpr size_t kMaxHeader = 256;

// One line (without the newline) within timeout_s per byte; false on timeout or a long line.
bool ReadLine(TcpSocket& s, std::string* line, double timeout_s) {
  line->clear();
  char c = 0;
  while (line->size() < kMaxHeader) {
    if (s.Receive(&c, 1, timeout_s) != 1) return false;
    if (c == '\n') return true;
    *line += c;
  }
  return false;
}

// Reads exactly n bytes (true) or fails (false) within timeout_s per read.
bool ReadExactly(TcpSocket& s, void* out, size_t n, double timeout_s) {
  auto* p = static_cast<uint8_t*>(out);
  size_t got = 0;
  while (got < n) {
    const long r = s.Receive(p + got, n - got, timeout_s);
    if (r <= 0) return false;
    got += static_cast<size_t>(r);
  }
  return true;
}

}  // namespace

std::optional<std::pair<std::string, int>> ParseNetCameraDevice(const std::string& device) {
  if (device.rfind("tcp:", 0) != 0) return std::nullopt;
  const auto colon = device.rfind(':');
  if (colon <= 4) return std::nullopt;
  const std::string host = device.substr(4, colon - 4), port = device.substr(colon + 1);
  if (host.empty() || port.empty() || port.find_first_not_of("0123456789") != std::string::npos ||
      port.size() > 5 || std::stoi(port) < 1 || std::stoi(port) > 65535) {
    return std::nullopt;
  }
  return std::make_pair(host, std::stoi(port));
}

bool SendFrame(TcpSocket& socket, const DepthFrame& f) {
  std::ostringstream h;
  h.precision(17);
  h << "kittwin-frame 1 " << f.K.width << ' ' << f.K.height << ' ' << f.K.fx << ' ' << f.K.fy
    << ' ' << f.K.cx << ' ' << f.K.cy << ' ' << f.timestamp_us << ' ' << f.depth_mm.size() * 2
    << ' ' << f.rgb.size() << '\n';
  std::string depth(f.depth_mm.size() * 2, '\0');
  for (size_t i = 0; i < f.depth_mm.size(); ++i) {
    depth[2 * i] = static_cast<char>(f.depth_mm[i] & 0xff);
    depth[2 * i + 1] = static_cast<char>(f.depth_mm[i] >> 8);
  }
  return socket.SendAll(h.str()) && socket.SendAll(depth) &&
         (f.rgb.empty() || socket.SendAll(f.rgb.data(), f.rgb.size()));
}

DepthFrame ReceiveFrame(TcpSocket& socket, double timeout_s, const std::string& what) {
  std::string header;
  if (!ReadLine(socket, &header, timeout_s)) {
    throw RuntimeFailure(what + ": no frame header within " + std::to_string(timeout_s) + " s");
  }
  std::istringstream in(header);
  std::string magic;
  int version = 0;
  size_t depth_bytes = 0, rgb_bytes = 0;
  DepthFrame f;
  in >> magic >> version >> f.K.width >> f.K.height >> f.K.fx >> f.K.fy >> f.K.cx >> f.K.cy >>
      f.timestamp_us >> depth_bytes >> rgb_bytes;
  const size_t pixels = static_cast<size_t>(std::max(0, f.K.width)) * std::max(0, f.K.height);
  if (!in || magic != "kittwin-frame" || version != 1 || depth_bytes != 2 * pixels ||
      (rgb_bytes != 0 && rgb_bytes != 3 * pixels) || pixels == 0) {
    throw RuntimeFailure(what + ": not a kittwin frame header: '" + header + "'");
  }
  std::string depth(depth_bytes, '\0');
  f.rgb.resize(rgb_bytes);
  if (!ReadExactly(socket, depth.data(), depth_bytes, timeout_s) ||
      !ReadExactly(socket, f.rgb.data(), rgb_bytes, timeout_s)) {
    throw RuntimeFailure(what + ": the frame was cut short");
  }
  f.depth_mm.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    f.depth_mm[i] = static_cast<uint16_t>(static_cast<uint8_t>(depth[2 * i]) |
                                          static_cast<uint8_t>(depth[2 * i + 1]) << 8);
  }
  return f;
}

bool SendIntrinsics(TcpSocket& socket, const CameraIntrinsics& K) {
  std::ostringstream h;
  h.precision(17);
  h << "kittwin-intrinsics 1 " << K.width << ' ' << K.height << ' ' << K.fx << ' ' << K.fy << ' '
    << K.cx << ' ' << K.cy << '\n';
  return socket.SendAll(h.str());
}

NetCamera::NetCamera(std::string host, int port, double timeout_s)
    : host_(std::move(host)), port_(port), timeout_s_(timeout_s) {}

void NetCamera::Open() {
  socket_ = TcpSocket::Connect(host_, port_, timeout_s_);
  const std::string what = "camera tcp:" + host_ + ":" + std::to_string(port_);
  std::string line, magic;
  int version = 0;
  if (!socket_.SendAll(std::string("intrinsics\n")) || !ReadLine(socket_, &line, timeout_s_)) {
    throw RuntimeFailure(what + ": no answer to the intrinsics request");
  }
  std::istringstream in(line);
  in >> magic >> version >> K_.width >> K_.height >> K_.fx >> K_.fy >> K_.cx >> K_.cy;
  if (!in || magic != "kittwin-intrinsics" || version != 1 || K_.width <= 0 || K_.height <= 0) {
    throw RuntimeFailure(what + ": not a kittwin intrinsics answer: '" + line + "'");
  }
}

DepthFrame NetCamera::DoCapture() {
  const std::string what = "camera tcp:" + host_ + ":" + std::to_string(port_);
  if (!socket_.is_open() || !socket_.SendAll(std::string("capture\n"))) {
    throw RuntimeFailure(what + ": not connected");
  }
  return ReceiveFrame(socket_, timeout_s_, what);
}

}  // namespace kittwin::real
