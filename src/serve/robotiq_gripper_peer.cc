#include "serve/robotiq_gripper_peer.h"

#include <modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace kittwin::serve {

// The protocols served here are the real backend's (src/real): its codecs and sockets.
using namespace kittwin::real;  // NOLINT(google-build-using-namespace)

namespace robotiq = real::robotiq;

hw::GripperStatus SimpleGripperModel::Step(double dt, const robotiq::Request& r) {
  if (!r.rACT) {  // reset
    s_ = hw::GripperStatus();
    activation_s_ = 0;
    return s_;
  }
  if (s_.gIMC != 3) {  // activation in progress
    s_.gIMC = 1;
    if (o_.activation_fault) {
      s_.gFLT = o_.activation_fault;
      return s_;
    }
    activation_s_ += dt;
    if (activation_s_ >= o_.activation_time_s) {
      s_.gACT = true;
      s_.gIMC = 3;
      pos_ = {0, 0, 0, 137};
    }
    return s_;
  }
  s_.gMOD = r.rMOD;
  s_.gGTO = r.rGTO;
  int moving = 0, contact = 0, at_target = 0;
  for (int f = 0; f < 3; ++f) {
    const int idx = r.rICF ? f : 0;
    const double target = r.rPR[idx];
    s_.gPR[f] = r.rPR[idx];
    const double speed = 100.0 + 400.0 * r.rSP[idx] / 255.0;  // counts/s
    if (!r.rGTO) {
      s_.gDT[f] = 0;
      ++moving;
      continue;
    }
    double p = pos_[f];
    const bool closing = target > p;
    double next = closing ? std::min(target, p + speed * dt) : std::max(target, p - speed * dt);
    if (closing && o_.object_at && p <= *o_.object_at && next >= *o_.object_at &&
        target > *o_.object_at) {
      next = *o_.object_at;
      s_.gDT[f] = 2;
      s_.gCU[f] = static_cast<uint8_t>(std::min(255, 20 + r.rFR[idx] / 2));
      ++contact;
    } else if (closing && o_.object_at && p == *o_.object_at && target > p) {
      s_.gDT[f] = 2;  // still pressed against the object
      ++contact;
    } else if (next == target) {
      s_.gDT[f] = 3;
      s_.gCU[f] = 0;
      ++at_target;
    } else {
      s_.gDT[f] = 0;
      ++moving;
    }
    pos_[f] = next;
    s_.gPO[f] = static_cast<uint8_t>(std::lround(next));
  }
  s_.gPR[3] = r.rPR[r.rICS ? 3 : 0];
  s_.gPO[3] = static_cast<uint8_t>(pos_[3]);
  s_.gDT[3] = 3;
  if (moving > 0) {
    s_.gSTA = 0;
  } else if (at_target == 3) {
    s_.gSTA = 3;
  } else if (contact == 3) {
    s_.gSTA = 2;
  } else {
    s_.gSTA = 1;
  }
  return s_;
}

RobotiqGripperPeer::RobotiqGripperPeer(GripperPeerOptions options) : options_(std::move(options)) {
  if (!options_.model) options_.model = std::make_shared<SimpleGripperModel>(options_.simple);
  modbus_t* ctx = modbus_new_tcp("127.0.0.1", options_.port);
  if (!ctx) throw std::runtime_error("modbus_new_tcp failed");
  listen_fd_ = modbus_tcp_listen(ctx, 1);
  if (listen_fd_ < 0) {
    modbus_free(ctx);
    throw std::runtime_error(std::string("modbus_tcp_listen failed: ") + modbus_strerror(errno));
  }
  sockaddr_in addr{};
  socklen_t len = sizeof(addr);
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  modbus_set_indication_timeout(ctx, 0, 20000);
  ctx_ = ctx;
  mapping_ = modbus_mapping_new(0, 0, robotiq::kNumRegisters, robotiq::kNumRegisters);
  thread_ = std::thread([this] { Loop(); });
}

RobotiqGripperPeer::~RobotiqGripperPeer() {
  Stop();
  if (mapping_) modbus_mapping_free(static_cast<modbus_mapping_t*>(mapping_));
  if (ctx_) {
    modbus_close(static_cast<modbus_t*>(ctx_));
    modbus_free(static_cast<modbus_t*>(ctx_));
  }
  if (listen_fd_ >= 0) close(listen_fd_);
}

void RobotiqGripperPeer::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

std::vector<int> RobotiqGripperPeer::unit_ids() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return unit_ids_;
}
std::vector<int> RobotiqGripperPeer::function_codes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return functions_;
}
robotiq::Request RobotiqGripperPeer::last_request() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return request_;
}

void RobotiqGripperPeer::Loop() {
  auto* ctx = static_cast<modbus_t*>(ctx_);
  auto* map = static_cast<modbus_mapping_t*>(mapping_);
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  auto step_model = [&] {
    const auto now = Clock::now();
    double elapsed = std::min(options_.max_elapsed_per_request_s,
                              std::chrono::duration<double>(now - last).count());
    last = now;
    robotiq::Registers regs{};
    std::copy(map->tab_registers, map->tab_registers + robotiq::kNumRegisters, regs.begin());
    const robotiq::Request req = robotiq::DecodeRequest(robotiq::UnpackRegisters(regs));
    hw::GripperStatus s;
    do {  // the real gripper updates at 100 Hz
      const double dt = std::min(elapsed, 0.01);
      s = options_.model->Step(dt, req);
      elapsed -= dt;
    } while (elapsed > 1e-9);
    if (forced_fault_) s.gFLT = forced_fault_;
    const robotiq::Registers out = robotiq::PackBytes(robotiq::Encode(s));
    std::copy(out.begin(), out.end(), map->tab_input_registers);
  };
  uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (poll(&p, 1, 20) <= 0) continue;
    int fd = listen_fd_;
    if (modbus_tcp_accept(ctx, &fd) < 0) continue;
    while (!stop_) {
      const int rc = modbus_receive(ctx, query);
      if (rc == 0) continue;  // not for us
      if (rc < 0) {
        if (errno == ETIMEDOUT) continue;
        break;  // client gone
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        unit_ids_.push_back(query[6]);
        functions_.push_back(query[7]);
      }
      if (silent_) continue;
      if (query[7] == 16 && rc >= 13 + 2 * robotiq::kNumRegisters) {
        // Record the request before replying, so a client that got its answer sees it here.
        robotiq::Bytes b{};
        std::copy(query + 13, query + 13 + 2 * robotiq::kNumRegisters, b.begin());
        std::lock_guard<std::mutex> lock(mutex_);
        request_ = robotiq::DecodeRequest(b);
      }
      step_model();
      modbus_reply(ctx, query, rc, map);
    }
    modbus_close(ctx);  // closes the client socket; the listener stays
  }
}

}  // namespace kittwin::serve
