// Small blocking TCP helpers for the real-cell clients (RTDE, URScript) and their test peers:
// an owning socket with timed connect/receive and whole-buffer send, and a listener on an
// ephemeral port. Times in seconds. Connect failures throw RuntimeFailure naming host and port.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace kittwin::real {

class TcpSocket {
 public:
  TcpSocket() = default;
  explicit TcpSocket(int fd) : fd_(fd) {}
  ~TcpSocket() { Close(); }
  TcpSocket(TcpSocket&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  TcpSocket& operator=(TcpSocket&& other) noexcept;
  TcpSocket(const TcpSocket&) = delete;
  TcpSocket& operator=(const TcpSocket&) = delete;

  /// Connects to host:port (IPv4 dotted or a resolvable name) within timeout_s; TCP_NODELAY on.
  /// Throws RuntimeFailure naming host and port on failure.
  static TcpSocket Connect(const std::string& host, int port, double timeout_s);

  /// Sends all of `data`; false if the peer is gone.
  bool SendAll(const void* data, size_t size);
  bool SendAll(const std::string& s) { return SendAll(s.data(), s.size()); }

  /// Waits up to timeout_s for data. Returns bytes read (> 0), 0 if the peer closed, -1 on
  /// timeout, -2 on an error.
  long Receive(void* buffer, size_t size, double timeout_s);

  /// Half-closes the sending side (the peer reads end of file).
  void ShutdownWrite();
  void Close();
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// Listens on 127.0.0.1 (or `address`) and accepts connections; port 0 picks an ephemeral port.
class TcpListener {
 public:
  explicit TcpListener(int port = 0, const std::string& address = "127.0.0.1");
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  int port() const { return port_; }
  /// Waits up to timeout_s for a client; an unopened socket on timeout.
  TcpSocket Accept(double timeout_s);
  void Close();

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace kittwin::real
