#include "real/rtde_client.h"

#include <sstream>

#include "common/error.h"
#include "common/log.h"

namespace kittwin::real {

using rtde::DataType;
using rtde::PackageType;

const char* ToString(RtdeHealth h) {
  switch (h) {
    case RtdeHealth::kNotConnected:
      return "not connected";
    case RtdeHealth::kStreaming:
      return "streaming";
    case RtdeHealth::kWatchdog:
      return "state package late";
    case RtdeHealth::kDisconnected:
      return "disconnected";
  }
  return "?";
}

RtdeClient::RtdeClient(RtdeOptions options) : options_(std::move(options)) {}

RtdeClient::~RtdeClient() { Close(); }

std::vector<std::string> RtdeClient::OutputNames() {
  std::vector<std::string> names = {"timestamp",  "actual_q",    "actual_qd",    "actual_TCP_pose",
                                    "robot_mode", "safety_mode", "runtime_state"};
  for (int i = 0; i < 4; ++i) names.push_back("output_int_register_" + std::to_string(24 + i));
  return names;
}

std::vector<std::string> RtdeClient::InputNames() {
  std::vector<std::string> names;
  for (int i = 0; i < 4; ++i) names.push_back("input_int_register_" + std::to_string(24 + i));
  for (int i = 0; i < 12; ++i) names.push_back("input_double_register_" + std::to_string(24 + i));
  return names;
}

std::string RtdeClient::Where() const {
  return "RTDE " + options_.host + ":" + std::to_string(options_.port);
}

rtde::Package RtdeClient::ReadPackage(double timeout_s, const std::string& step) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  uint8_t buf[4096];
  while (true) {
    if (auto p = framer_.Pop()) return *p;
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) throw RuntimeFailure(Where() + ": no reply to " + step);
    const long n = socket_.Receive(buf, sizeof(buf), left);
    if (n == 0) throw RuntimeFailure(Where() + ": controller closed the connection during " + step);
    if (n == -2) throw RuntimeFailure(Where() + ": socket error during " + step);
    if (n > 0) framer_.Push(buf, static_cast<size_t>(n));
  }
}

rtde::Package RtdeClient::Request(PackageType type, const std::vector<uint8_t>& payload) {
  const std::string step = std::string("request '") + static_cast<char>(type) + "'";
  const auto bytes = rtde::Encode(type, payload);
  if (!socket_.SendAll(bytes.data(), bytes.size())) {
    throw RuntimeFailure(Where() + ": cannot send " + step);
  }
  while (true) {
    rtde::Package p = ReadPackage(options_.connect_timeout_s, step);
    if (p.type == PackageType::kTextMessage) {
      const auto m = rtde::DecodeTextMessage(p.payload);
      KITTWIN_LOG(kInfo, Where() << " says: " << m.message);
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(m);
      continue;
    }
    if (p.type == PackageType::kDataPackage) continue;  // stale data from an earlier connection
    if (p.type != type) {
      throw RuntimeFailure(Where() + ": expected a reply of type '" + static_cast<char>(type) +
                           "', got type " + std::to_string(static_cast<int>(p.type)));
    }
    return p;
  }
}

void RtdeClient::Connect() {
  Close();
  framer_ = rtde::Framer();
  socket_ = TcpSocket::Connect(options_.host, options_.port, options_.connect_timeout_s);

  {  // protocol version
    rtde::Writer w;
    w.U16(rtde::kProtocolVersion);
    rtde::Package p = Request(PackageType::kRequestProtocolVersion, w.bytes());
    rtde::Reader r(p.payload);
    if (r.U8() != 1) {
      socket_.Close();
      throw RuntimeFailure(Where() +
                           ": the controller rejected RTDE protocol version 2 (kittwin needs a "
                           "CB3 with software >= 3.4 or an e-Series controller)");
    }
  }
  {  // controller version
    rtde::Package p = Request(PackageType::kGetUrControlVersion, {});
    rtde::Reader r(p.payload);
    version_.major = r.U32();
    version_.minor = r.U32();
    version_.bugfix = r.U32();
    version_.build = r.U32();
  }
  const std::vector<std::string> outputs = OutputNames();
  {  // output recipe
    rtde::Writer w;
    w.F64(options_.frequency_hz);
    w.Raw(rtde::JoinNames(outputs));
    rtde::Package p = Request(PackageType::kSetupOutputs, w.bytes());
    rtde::Reader r(p.payload);
    output_recipe_ = r.U8();
    const auto types = rtde::SplitNames(r.Rest());
    std::string missing;
    output_types_.clear();
    for (size_t i = 0; i < types.size(); ++i) {
      auto t = rtde::ParseDataType(types[i]);
      if (!t) {
        missing += (missing.empty() ? "" : ", ") + (i < outputs.size() ? outputs[i] : "?") + " (" +
                   types[i] + ")";
      } else {
        output_types_.push_back(*t);
      }
    }
    if (!missing.empty() || types.size() != outputs.size() || output_recipe_ == 0) {
      socket_.Close();
      throw RuntimeFailure(Where() + ": output recipe refused; unknown variable(s): " +
                           (missing.empty() ? std::string("(type count mismatch)") : missing));
    }
  }
  const std::vector<std::string> inputs = InputNames();
  {  // input recipe
    rtde::Writer w;
    w.Raw(rtde::JoinNames(inputs));
    rtde::Package p = Request(PackageType::kSetupInputs, w.bytes());
    rtde::Reader r(p.payload);
    input_recipe_ = r.U8();
    const auto types = rtde::SplitNames(r.Rest());
    std::string in_use, missing;
    input_types_.clear();
    for (size_t i = 0; i < types.size(); ++i) {
      const std::string name = i < inputs.size() ? inputs[i] : "?";
      auto t = rtde::ParseDataType(types[i]);
      if (types[i] == "IN_USE") {
        in_use += (in_use.empty() ? "" : ", ") + name;
      } else if (!t) {
        missing += (missing.empty() ? "" : ", ") + name + " (" + types[i] + ")";
      } else {
        input_types_.push_back(*t);
      }
    }
    if (!in_use.empty()) {
      socket_.Close();
      throw RuntimeFailure(Where() +
                           ": input register(s) already in use by another RTDE client, "
                           "fieldbus or URCap: " +
                           in_use);
    }
    if (!missing.empty() || types.size() != inputs.size() || input_recipe_ == 0) {
      socket_.Close();
      throw RuntimeFailure(Where() + ": input recipe refused; unknown variable(s): " +
                           (missing.empty() ? std::string("(type count mismatch)") : missing));
    }
  }
  {  // start
    rtde::Package p = Request(PackageType::kStart, {});
    rtde::Reader r(p.payload);
    if (r.U8() != 1) {
      socket_.Close();
      throw RuntimeFailure(Where() + ": the controller refused to start the data stream");
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = RtdeState();
    health_message_.clear();
    max_gap_s_ = 0;
    last_package_ = std::chrono::steady_clock::now();
  }
  stop_ = false;
  health_ = RtdeHealth::kStreaming;
  reader_ = std::thread([this] { ReaderLoop(); });
  KITTWIN_LOG(kInfo, Where() << ": connected, controller " << version_.ToString());
}

void RtdeClient::Close() {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
  if (socket_.is_open()) {
    const auto bytes = rtde::Encode(PackageType::kPause, {});
    {
      std::lock_guard<std::mutex> lock(send_mutex_);
      socket_.SendAll(bytes.data(), bytes.size());
    }
    socket_.Close();
  }
  if (health_ == RtdeHealth::kStreaming) health_ = RtdeHealth::kNotConnected;
  cv_.notify_all();
}

void RtdeClient::SetHealth(RtdeHealth h, const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (health_ != RtdeHealth::kStreaming) return;  // the first cause is the one reported
    health_message_ = message;
    health_ = h;
  }
  KITTWIN_LOG(kWarn, Where() << ": " << message);
  cv_.notify_all();
}

std::string RtdeClient::health_message() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return health_message_;
}

void RtdeClient::ReaderLoop() {
  uint8_t buf[8192];
  // Where each output field lands: index in the recipe order of OutputNames().
  while (!stop_) {
    const long n = socket_.Receive(buf, sizeof(buf), 0.005);
    const auto now = std::chrono::steady_clock::now();
    if (n == 0 || n == -2) {
      SetHealth(RtdeHealth::kDisconnected,
                n == 0 ? "the controller closed the RTDE connection" : "RTDE socket error");
      return;
    }
    if (n > 0) {
      framer_.Push(buf, static_cast<size_t>(n));
      try {
        while (auto p = framer_.Pop()) {
          if (p->type == PackageType::kTextMessage) {
            const auto m = rtde::DecodeTextMessage(p->payload);
            KITTWIN_LOG(kInfo, Where() << " says: " << m.message);
            std::lock_guard<std::mutex> lock(mutex_);
            messages_.push_back(m);
            continue;
          }
          if (p->type != PackageType::kDataPackage) continue;  // e.g. the pause reply
          rtde::Reader r(p->payload);
          if (r.U8() != output_recipe_) continue;
          RtdeState s;
          std::vector<rtde::Value> v;
          v.reserve(output_types_.size());
          for (DataType t : output_types_) v.push_back(r.Get(t));
          auto vec6 = [&](size_t i) {
            if (auto a = std::get_if<std::array<double, 6>>(&v[i])) return *a;
            return std::array<double, 6>{};
          };
          s.timestamp_s = rtde::AsDouble(v[0]);
          s.actual_q = vec6(1);
          s.actual_qd = vec6(2);
          s.actual_TCP_pose = vec6(3);
          s.robot_mode = static_cast<int32_t>(rtde::AsDouble(v[4]));
          s.safety_mode = static_cast<int32_t>(rtde::AsDouble(v[5]));
          s.runtime_state = static_cast<uint32_t>(rtde::AsDouble(v[6]));
          for (int i = 0; i < 4; ++i)
            s.output_int[i] = static_cast<int32_t>(rtde::AsDouble(v[7 + i]));
          {
            std::lock_guard<std::mutex> lock(mutex_);
            const double gap = std::chrono::duration<double>(now - last_package_).count();
            if (gap > max_gap_s_) max_gap_s_ = gap;
            last_package_ = now;
            s.sequence = latest_.sequence + 1;
            latest_ = s;
          }
          cv_.notify_all();
        }
      } catch (const RuntimeFailure& e) {
        SetHealth(RtdeHealth::kDisconnected, std::string("malformed package: ") + e.what());
        return;
      }
    }
    double gap;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      gap = std::chrono::duration<double>(now - last_package_).count();
    }
    if (gap > options_.watchdog_s && health_ == RtdeHealth::kStreaming) {
      std::ostringstream m;
      m << "no state package for " << static_cast<int>(gap * 1000) << " ms (watchdog "
        << static_cast<int>(options_.watchdog_s * 1000) << " ms)";
      SetHealth(RtdeHealth::kWatchdog, m.str());
    }
  }
}

RtdeState RtdeClient::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::optional<RtdeState> RtdeClient::WaitForNext(uint64_t after_sequence) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto timeout = std::chrono::duration<double>(options_.watchdog_s * 1.5);
  cv_.wait_for(lock, timeout, [&] {
    return latest_.sequence > after_sequence || health_ != RtdeHealth::kStreaming;
  });
  if (health_ != RtdeHealth::kStreaming || latest_.sequence <= after_sequence) return std::nullopt;
  return latest_;
}

bool RtdeClient::Send(const RtdeInputs& inputs) {
  if (!socket_.is_open() || input_types_.size() != 16) return false;
  rtde::Writer w;
  w.U8(input_recipe_);
  for (int i = 0; i < 4; ++i) w.I32(inputs.ints[i]);
  for (int i = 0; i < 12; ++i) w.F64(inputs.doubles[i]);
  const auto bytes = rtde::Encode(PackageType::kDataPackage, w.bytes());
  std::lock_guard<std::mutex> lock(send_mutex_);
  return socket_.SendAll(bytes.data(), bytes.size());
}

bool RtdeClient::SendText(const std::string& message) {
  if (!socket_.is_open()) return false;
  const auto bytes =
      rtde::Encode(PackageType::kTextMessage, rtde::EncodeTextMessage({message, "kittwin", 3}));
  std::lock_guard<std::mutex> lock(send_mutex_);
  return socket_.SendAll(bytes.data(), bytes.size());
}

std::vector<rtde::TextMessage> RtdeClient::TakeMessages() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<rtde::TextMessage> out;
  out.swap(messages_);
  return out;
}

double RtdeClient::max_gap_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return max_gap_s_;
}

}  // namespace kittwin::real
