#include "serve/ur_controller_peer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include "real/motion_guard.h"
#include "real/rtde_protocol.h"

namespace kittwin::serve {

// The protocols served here are the real backend's (src/real): its codecs and sockets.
using namespace kittwin::real;  // NOLINT(google-build-using-namespace)

using real::rtde::DataType;
using real::rtde::PackageType;
namespace rtde = real::rtde;
using SteadyClock = std::chrono::steady_clock;

void KinematicArmModel::Step(double dt, const robot::JointVector* target, bool) {
  if (!target) {
    qd_.setZero();
    return;
  }
  const robot::JointVector prev = q_;
  for (int j = 0; j < 6; ++j) {
    const double step = std::clamp((*target)[j] - q_[j], -max_speed_ * dt, max_speed_ * dt);
    q_[j] += step;
  }
  qd_ = (q_ - prev) / dt;
}

namespace {

// Register number of "prefixN" names, or -1.
int RegisterNumber(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return -1;
  const std::string n = name.substr(prefix.size());
  if (n.empty() || n.size() > 2 || !std::all_of(n.begin(), n.end(), ::isdigit)) return -1;
  const int r = std::stoi(n);
  return r < 48 ? r : -1;
}

std::optional<DataType> TypeOf(const std::string& name) {
  if (name == "timestamp" || name == "speed_slider_fraction") return DataType::kDouble;
  if (name == "actual_q" || name == "actual_qd" || name == "actual_TCP_pose" ||
      name == "target_q" || name == "actual_TCP_speed") {
    return DataType::kVector6d;
  }
  if (name == "robot_mode" || name == "safety_mode") return DataType::kInt32;
  if (name == "runtime_state") return DataType::kUint32;
  if (RegisterNumber(name, "output_int_register_") >= 0) return DataType::kInt32;
  if (RegisterNumber(name, "output_double_register_") >= 0) return DataType::kDouble;
  if (RegisterNumber(name, "input_int_register_") >= 0) return DataType::kInt32;
  if (RegisterNumber(name, "input_double_register_") >= 0) return DataType::kDouble;
  return std::nullopt;
}

std::array<double, 6> ToArray(const robot::JointVector& v) {
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

UrControllerPeer::UrControllerPeer(UrPeerOptions options)
    : options_(std::move(options)),
      rtde_(options_.rtde_port),
      script_(options_.script_port),
      robot_mode_(options_.robot_mode),
      safety_mode_(options_.safety_mode) {
  if (!options_.model) options_.model = std::make_shared<KinematicArmModel>(options_.q0);
  rtde_thread_ = std::thread([this] { RtdeLoop(); });
  script_thread_ = std::thread([this] { ScriptLoop(); });
}

UrControllerPeer::~UrControllerPeer() { Stop(); }

void UrControllerPeer::Stop() {
  stop_ = true;
  if (rtde_thread_.joinable()) rtde_thread_.join();
  if (script_thread_.joinable()) script_thread_.join();
}

std::vector<PeerCommand> UrControllerPeer::commands() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return commands_;
}
std::vector<std::string> UrControllerPeer::programs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return programs_;
}
std::vector<uint16_t> UrControllerPeer::requested_versions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return versions_;
}
int UrControllerPeer::setpoints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return setpoints_;
}
robot::JointVector UrControllerPeer::q() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return options_.model->q();
}
int32_t UrControllerPeer::safety_mode() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return safety_mode_;
}

void UrControllerPeer::SetRobotMode(int32_t mode) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_mode_ = mode;
}
void UrControllerPeer::SetSafetyMode(int32_t mode) {
  std::lock_guard<std::mutex> lock(mutex_);
  safety_mode_ = mode;
}

void UrControllerPeer::ScriptLoop() {
  while (!stop_) {
    real::TcpSocket c = script_.Accept(0.02);
    if (!c.is_open()) continue;
    std::string program;
    char buf[4096];
    const auto t0 = SteadyClock::now();
    while (!stop_ && std::chrono::duration<double>(SteadyClock::now() - t0).count() < 2.0) {
      const long n = c.Receive(buf, sizeof(buf), 0.02);
      if (n == 0 || n == -2) break;
      if (n > 0) program.append(buf, static_cast<size_t>(n));
    }
    bool replacing = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      replacing = program_running_;
    }
    if (replacing && options_.program_replace_delay_s > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.program_replace_delay_s));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    programs_.push_back(program);
    if (program.find("def kittwin_stop():") != std::string::npos) {
      // A new program replaces the running one: stopj, then the stop program ends.
      program_running_ = false;
      streaming_ = false;
      runtime_state_ = 1;
    } else if (program.find("def kittwin_control():") != std::string::npos &&
               options_.run_programs && robot_mode_ == 7 && safety_mode_ == 1) {
      program_running_ = true;
      start_delay_ticks_ = 3;
      runtime_state_ = 1;
      streaming_ = false;
      last_id_ = in_int_[24];
      out_int_[24] = last_id_;
      out_int_[25] = 0;
      out_int_[26] = 0;
      heartbeat_ = 0;
      out_int_[27] = 0;
    }
  }
}

void UrControllerPeer::RtdeLoop() {
  while (!stop_) {
    real::TcpSocket c = rtde_.Accept(0.02);
    if (c.is_open()) Serve(c);
  }
}

void UrControllerPeer::Tick(double dt) {
  time_s_ += dt;
  ArmModel& model = *options_.model;
  if (!program_running_ || safety_mode_ != 1 || robot_mode_ != 7) {
    model.Step(dt, nullptr, false);
    return;
  }
  if (start_delay_ticks_ > 0) {
    if (--start_delay_ticks_ > 0) {
      model.Step(dt, nullptr, false);
      return;
    }
    runtime_state_ = 2;
  }
  heartbeat_++;
  out_int_[27] = heartbeat_;
  auto input_target = [&] {
    robot::JointVector q;
    for (int j = 0; j < 6; ++j) q[j] = in_double_[24 + j];
    return q;
  };
  auto end_stream = [&](int32_t error) {
    streaming_ = false;
    if (error == 0) {
      out_int_[25] = 2;
    } else {
      out_int_[26] = error;
      out_int_[25] = 3;
    }
  };
  const robot::JointVector* target = nullptr;
  if (streaming_) {
    if (in_int_[24] != stream_id_) {
      end_stream(3);
    } else {
      const int32_t seq = in_int_[26];
      if (seq != stream_seq_) {
        // Count the sequence's advance, not this tick: a loaded machine can run two host
        // setpoints between two ticks of this thread, and the host still wrote both.
        setpoints_ += seq - stream_seq_;
        stream_seq_ = seq;
        stream_target_ = input_target();
        stale_s_ = 0;
      } else if (in_int_[27] == 1) {
        const bool arrived = (model.q() - stream_target_).cwiseAbs().maxCoeff() < 0.005;
        if (!model.busy() && (arrived || options_.done_without_arriving)) {
          end_stream(0);
        } else {
          settle_s_ += dt;
          if (settle_s_ > options_.settle_timeout_s) end_stream(4);
        }
      } else {
        stale_s_ += dt;
        if (stale_s_ > in_double_[35]) end_stream(1);
      }
      if (streaming_) target = &stream_target_;
    }
  }
  if (!streaming_) {
    const int32_t id = in_int_[24];
    if (id != last_id_) {
      last_id_ = id;
      const int32_t cmd = in_int_[25];
      out_int_[26] = 0;
      out_int_[25] = 1;
      out_int_[24] = id;
      if (cmd == 3) {
        out_int_[25] = 2;  // stopj: the model stops below
      } else if (cmd == 4 || cmd == 1) {
        // servoj stream (movej is emulated as a stream whose only setpoint is the target)
        streaming_ = true;
        stream_id_ = id;
        stream_seq_ = in_int_[26];
        stream_target_ = input_target();
        stale_s_ = settle_s_ = 0;
        if (cmd == 1) in_int_[27] = 1;
        target = &stream_target_;
      } else {
        out_int_[26] = 2;
        out_int_[25] = 3;
      }
    }
  }
  model.Step(dt, target, streaming_ && in_int_[27] == 1);
}

void UrControllerPeer::Serve(real::TcpSocket& c) {
  rtde::Framer framer;
  bool streaming = false;
  auto next_tick = SteadyClock::now();
  const auto period = std::chrono::microseconds(8000);
  uint8_t buf[8192];
  auto reply = [&](PackageType type, const rtde::Writer& w) {
    const auto bytes = rtde::Encode(type, w.bytes());
    c.SendAll(bytes.data(), bytes.size());
  };
  // A setup request's answer: each name's type, or the word `refusal` gives it ("NOT_FOUND",
  // "IN_USE"); where none is refused and there is one, `accepted` and the names become `chosen`.
  auto answer_setup = [&](PackageType type, const std::vector<std::string>& names, uint8_t accepted,
                          std::vector<std::string>& chosen, auto refusal) {
    std::vector<std::string> types;
    bool ok = !names.empty();
    for (const auto& name : names) {
      const char* refused = refusal(name);
      ok = ok && !refused;
      types.push_back(refused ? std::string(refused) : std::string(rtde::ToString(*TypeOf(name))));
    }
    if (ok) {
      std::lock_guard<std::mutex> lock(mutex_);
      chosen = names;
    }
    rtde::Writer w;
    w.U8(ok ? accepted : 0);
    w.Raw(rtde::JoinNames(types));
    reply(type, w);
  };
  while (!stop_) {
    double wait = 0.01;
    if (streaming) {
      wait = std::max(0.0, std::chrono::duration<double>(next_tick - SteadyClock::now()).count());
    }
    const long n = c.Receive(buf, sizeof(buf), wait);
    if (n == 0 || n == -2) return;
    if (n > 0) {
      framer.Push(buf, static_cast<size_t>(n));
      while (auto p = framer.Pop()) {
        rtde::Reader r(p->payload);
        rtde::Writer w;
        switch (p->type) {
          case PackageType::kRequestProtocolVersion: {
            const uint16_t v = r.U16();
            {
              std::lock_guard<std::mutex> lock(mutex_);
              versions_.push_back(v);
            }
            w.U8(options_.accept_protocol_v2 && v == 2 ? 1 : 0);
            reply(p->type, w);
            break;
          }
          case PackageType::kGetUrControlVersion:
            w.U32(3);
            w.U32(15);
            w.U32(7);
            w.U32(106331);
            reply(p->type, w);
            break;
          case PackageType::kSetupOutputs:
            r.F64();  // frequency
            answer_setup(p->type, rtde::SplitNames(r.Rest()), 1, output_names_,
                         [&](const std::string& name) -> const char* {
                           const bool known = TypeOf(name) &&
                                              !Contains(options_.unknown_outputs, name) &&
                                              name.rfind("input_", 0) != 0;
                           return known ? nullptr : "NOT_FOUND";
                         });
            break;
          case PackageType::kSetupInputs:
            answer_setup(p->type, rtde::SplitNames(r.Rest()), 2, input_names_,
                         [&](const std::string& name) -> const char* {
                           if (Contains(options_.inputs_in_use, name)) return "IN_USE";
                           const bool known = TypeOf(name) && name.rfind("input_", 0) == 0;
                           return known ? nullptr : "NOT_FOUND";
                         });
            break;
          case PackageType::kStart:
            w.U8(output_names_.empty() ? 0 : 1);
            reply(p->type, w);
            streaming = !output_names_.empty();
            next_tick = SteadyClock::now();
            break;
          case PackageType::kPause:
            w.U8(1);
            reply(p->type, w);
            streaming = false;
            break;
          case PackageType::kDataPackage: {
            if (r.U8() != 2) break;
            std::lock_guard<std::mutex> lock(mutex_);
            for (const auto& name : input_names_) {
              const auto t = *TypeOf(name);
              const rtde::Value v = r.Get(t);
              if (int k = RegisterNumber(name, "input_int_register_"); k >= 0) {
                in_int_[k] = std::get<int32_t>(v);
              } else if (int d = RegisterNumber(name, "input_double_register_"); d >= 0) {
                in_double_[d] = std::get<double>(v);
              }
            }
            if (in_int_[24] != last_logged_id_) {
              last_logged_id_ = in_int_[24];
              commands_.push_back({in_int_[24], in_int_[25], setpoints_});
            }
            break;
          }
          default:
            break;  // text messages and unknown types are ignored
        }
      }
    }
    if (!streaming || SteadyClock::now() < next_tick) continue;
    next_tick += period;
    if (next_tick < SteadyClock::now() - std::chrono::milliseconds(50)) {
      next_tick = SteadyClock::now();
    }
    rtde::Writer w;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      Tick(0.008);
      if (options_.fault != UrPeerOptions::Fault::kNone && !fault_struck_ &&
          setpoints_ >= options_.fault_after_setpoints) {
        fault_struck_ = true;
        switch (options_.fault) {
          case UrPeerOptions::Fault::kProtectiveStop:
            safety_mode_ = 3;
            runtime_state_ = 4;  // the program is paused by the stop
            streaming_ = false;
            break;
          case UrPeerOptions::Fault::kDropConnection:
            lock.unlock();
            c.Close();
            return;
          case UrPeerOptions::Fault::kSlowPacket:
            lock.unlock();
            std::this_thread::sleep_for(
                std::chrono::duration<double>(options_.slow_packet_delay_s));
            next_tick = SteadyClock::now();
            continue;
          case UrPeerOptions::Fault::kNone:
            break;
        }
      }
      w.U8(1);
      const robot::JointVector q = options_.model->q();
      const Pose X = real::Ur10Flange(q);
      const Eigen::AngleAxisd aa(X.linear());
      const Eigen::Vector3d rv = aa.axis() * aa.angle();
      const std::array<double, 6> tcp = {
          X.translation().x(), X.translation().y(), X.translation().z(), rv.x(), rv.y(), rv.z()};
      for (const auto& name : output_names_) {
        if (name == "timestamp") {
          w.F64(time_s_);
        } else if (name == "actual_q" || name == "target_q") {
          w.Put(DataType::kVector6d, ToArray(q));
        } else if (name == "actual_qd") {
          w.Put(DataType::kVector6d, ToArray(options_.model->qd()));
        } else if (name == "actual_TCP_pose") {
          w.Put(DataType::kVector6d, tcp);
        } else if (name == "actual_TCP_speed") {
          w.Put(DataType::kVector6d, std::array<double, 6>{});
        } else if (name == "robot_mode") {
          w.I32(robot_mode_);
        } else if (name == "safety_mode") {
          w.I32(safety_mode_);
        } else if (name == "runtime_state") {
          w.U32(runtime_state_);
        } else if (name == "speed_slider_fraction") {
          w.F64(1.0);
        } else if (int k = RegisterNumber(name, "output_int_register_"); k >= 0) {
          w.I32(out_int_[k]);
        } else {
          w.F64(0.0);
        }
      }
    }
    const auto bytes = rtde::Encode(PackageType::kDataPackage, w.bytes());
    if (!c.SendAll(bytes.data(), bytes.size())) return;
    ++packages_sent_;
  }
}

}  // namespace kittwin::serve
