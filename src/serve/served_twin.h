// The twin as a controller (`kittwin serve`): the simulated cell of one iteration's layout (as
// `kittwin bench` lays it out: Rng::ForIteration(seed, i).Derive("layout"), sensor noise from
// .Derive("sensor")) behind the protocols the real backend speaks, on 127.0.0.1: RTDE + the
// script port (UrControllerPeer over SimArmModel), Modbus TCP (RobotiqGripperPeer over
// SimGripperModel) and the camera's frames (the NetCamera protocol over SimCamera). Port 0 picks
// a free port. The constructor throws RuntimeFailure when a port cannot be opened.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "real/tcp_socket.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "serve/robotiq_gripper_peer.h"
#include "serve/sim_backed_models.h"
#include "serve/ur_controller_peer.h"
#include "sim/sim_cell.h"

namespace kittwin::serve {

struct ServeOptions {
  int rtde_port = 0, script_port = 0, modbus_port = 0, camera_port = 0;
  uint64_t seed = 0;
  int iteration = 0;
  std::optional<robot::JointVector> start_q;  // hardware.start_joints; else the twin's home
  double settle_timeout_s = 120;  // the twin executes a stream after its last setpoint
};

class ServedTwin {
 public:
  ServedTwin(const scene::Scene& scene, const ServeOptions& options);
  ~ServedTwin();
  ServedTwin(const ServedTwin&) = delete;
  ServedTwin& operator=(const ServedTwin&) = delete;

  int rtde_port() const { return ur_->rtde_port(); }
  int script_port() const { return ur_->script_port(); }
  int modbus_port() const { return gripper_->port(); }
  int camera_port() const { return camera_listener_.port(); }
  /// The simulated cell (truth, for scoring): read it only while no motion is under way.
  sim::SimCell& cell() { return *cell_; }
  const scene::Layout& layout() const { return layout_; }
  int frames_sent() const { return frames_sent_; }
  int motions_executed() const { return static_cast<int>(arm_model_->results().size()); }

 private:
  void CameraLoop(const scene::Scene& scene, Rng sensor_rng);

  scene::Layout layout_;
  std::unique_ptr<sim::SimCell> cell_;
  std::shared_ptr<SimArmModel> arm_model_;
  std::unique_ptr<UrControllerPeer> ur_;
  std::unique_ptr<RobotiqGripperPeer> gripper_;
  real::TcpListener camera_listener_;
  std::thread camera_thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> frames_sent_{0};
};

}  // namespace kittwin::serve
