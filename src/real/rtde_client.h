// RTDE client for a UR controller (CB3 >= 3.4 or e-Series), protocol version 2: handshake
// (version, controller version, output and input recipes, start), a reader thread that decodes
// the state packages (125 Hz by default) and a watchdog that declares the connection lost when no
// package arrives for longer than watchdog_s. Connect() throws RuntimeFailure with a clear cause
// (no answer, wrong protocol version, unknown variable, input register in use); afterwards,
// expected events (lost connection, late package) are reported through health(), never thrown.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "real/rtde_protocol.h"
#include "real/tcp_socket.h"

namespace kittwin::real {

/// One decoded state package of the standard output recipe.
struct RtdeState {
  uint64_t sequence = 0;                    // 1, 2, ... packages received since Connect
  double timestamp_s = 0;                   // controller time
  std::array<double, 6> actual_q{};         // rad
  std::array<double, 6> actual_qd{};        // rad/s
  std::array<double, 6> actual_TCP_pose{};  // m, rotation vector, in the base frame
  int32_t robot_mode = -1;                  // 7 = running
  int32_t safety_mode = 0;                  // 1 = normal, 3 = protective stop
  uint32_t runtime_state = 0;               // 2 = playing
  std::array<int32_t, 4> output_int{};      // output_int_register_24..27
};

/// The input recipe kittwin writes: input_int_register_24..27, input_double_register_24..35.
struct RtdeInputs {
  std::array<int32_t, 4> ints{};
  std::array<double, 12> doubles{};
};

enum class RtdeHealth {
  kNotConnected,
  kStreaming,     // packages arrive in time
  kWatchdog,      // a package was later than watchdog_s (latched until the next Connect)
  kDisconnected,  // the controller closed the connection or a socket error
};
const char* ToString(RtdeHealth h);

struct RtdeOptions {
  std::string host = "127.0.0.1";
  int port = rtde::kDefaultPort;
  double frequency_hz = 125.0;  // CB3 maximum
  double connect_timeout_s = 2.0;
  double watchdog_s = 0.1;  // a missed state package for longer = connection lost
};

class RtdeClient {
 public:
  explicit RtdeClient(RtdeOptions options);
  ~RtdeClient();
  RtdeClient(const RtdeClient&) = delete;
  RtdeClient& operator=(const RtdeClient&) = delete;

  /// The names of the standard output recipe (RtdeState) and input recipe (RtdeInputs).
  static std::vector<std::string> OutputNames();
  static std::vector<std::string> InputNames();

  /// Connects and runs the handshake, then starts the stream and the reader thread. Throws
  /// RuntimeFailure naming the controller and the failing step.
  void Connect();
  /// Sends pause (best effort) and closes the socket; joins the reader thread.
  void Close();

  RtdeHealth health() const { return health_.load(); }
  bool streaming() const { return health() == RtdeHealth::kStreaming; }
  /// Why the connection is not streaming (empty while streaming).
  std::string health_message() const;
  const rtde::ControllerVersion& controller_version() const { return version_; }
  const RtdeOptions& options() const { return options_; }

  /// The latest state (sequence 0 before the first package).
  RtdeState Latest() const;
  /// Waits for a package newer than `after_sequence`; nullopt when the connection is no longer
  /// streaming or none came within the watchdog period.
  std::optional<RtdeState> WaitForNext(uint64_t after_sequence);

  /// Writes the input registers (one data package); false if the socket is gone.
  bool Send(const RtdeInputs& inputs);
  /// Sends a text message to the controller log (best effort).
  bool SendText(const std::string& message);
  /// Text messages received from the controller since the last call.
  std::vector<rtde::TextMessage> TakeMessages();
  /// The largest gap between two state packages seen so far (s), for diagnostics.
  double max_gap_s() const;

 private:
  rtde::Package Request(rtde::PackageType type, const std::vector<uint8_t>& payload);
  rtde::Package ReadPackage(double timeout_s, const std::string& step);
  void ReaderLoop();
  void SetHealth(RtdeHealth h, const std::string& message);
  std::string Where() const;

  RtdeOptions options_;
  TcpSocket socket_;
  rtde::Framer framer_;
  rtde::ControllerVersion version_;
  uint8_t output_recipe_ = 0;
  uint8_t input_recipe_ = 0;
  std::vector<rtde::DataType> output_types_;
  std::vector<rtde::DataType> input_types_;

  std::thread reader_;
  std::atomic<bool> stop_{false};
  std::atomic<RtdeHealth> health_{RtdeHealth::kNotConnected};
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  RtdeState latest_;
  std::string health_message_;
  std::vector<rtde::TextMessage> messages_;
  std::chrono::steady_clock::time_point last_package_;
  double max_gap_s_ = 0;
  std::mutex send_mutex_;
};

}  // namespace kittwin::real
