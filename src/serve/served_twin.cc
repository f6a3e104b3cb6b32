#include "serve/served_twin.h"

#include "common/log.h"
#include "common/rng.h"
#include "real/net_camera.h"
#include "sim/sim_camera.h"

namespace kittwin::serve {

namespace {

scene::Layout LayoutOf(const scene::Scene& scene, const ServeOptions& o) {
  Rng rng = Rng::ForIteration(o.seed, static_cast<uint64_t>(o.iteration)).Derive("layout");
  return scene::SampleLayout(scene, rng);
}

}  // namespace

ServedTwin::ServedTwin(const scene::Scene& scene, const ServeOptions& o)
    : layout_(LayoutOf(scene, o)),
      cell_(std::make_unique<sim::SimCell>(scene, layout_)),
      camera_listener_(o.camera_port) {
  if (o.start_q) cell_->arm().ResetTo(*o.start_q);
  arm_model_ = std::make_shared<SimArmModel>(cell_->arm(), cell_->clock());
  UrPeerOptions ao;
  ao.model = arm_model_;
  ao.settle_timeout_s = o.settle_timeout_s;
  ao.rtde_port = o.rtde_port;
  ao.script_port = o.script_port;
  ur_ = std::make_unique<UrControllerPeer>(ao);
  GripperPeerOptions go;
  go.model = std::make_shared<SimGripperModel>(cell_->gripper(), cell_->clock());
  go.max_elapsed_per_request_s = 0.02;
  go.port = o.modbus_port;
  gripper_ = std::make_unique<RobotiqGripperPeer>(go);
  const Rng sensor = Rng::ForIteration(o.seed, static_cast<uint64_t>(o.iteration)).Derive("sensor");
  camera_thread_ = std::thread([this, scene, sensor] { CameraLoop(scene, sensor); });
}

ServedTwin::~ServedTwin() {
  stop_ = true;
  if (camera_thread_.joinable()) camera_thread_.join();
  gripper_->Stop();
  ur_->Stop();
}

// One client at a time; every "capture" line is answered with a frame of the simulated camera
// (made in this thread, which owns its renderer).
void ServedTwin::CameraLoop(const scene::Scene& scene, Rng sensor_rng) {
  sim::SimCamera camera(cell_->world(), scene.camera, sensor_rng, {}, &cell_->clock());
  while (!stop_) {
    real::TcpSocket client = camera_listener_.Accept(0.1);
    if (!client.is_open()) continue;
    std::string line;
    char buf[64];
    while (!stop_) {
      const long n = client.Receive(buf, sizeof(buf), 0.1);
      if (n == -1) continue;
      if (n <= 0) break;
      line.append(buf, static_cast<size_t>(n));
      size_t eol;
      bool gone = false;
      while ((eol = line.find('\n')) != std::string::npos) {
        const std::string request = line.substr(0, eol);
        line.erase(0, eol + 1);
        if (request == "intrinsics") {
          gone = !real::SendIntrinsics(client, camera.Intrinsics());
        } else if (request == "capture") {
          const DepthFrame f = camera.Capture();
          ++frames_sent_;  // before the send: a client that has the frame sees it counted
          gone = !real::SendFrame(client, f);
        }
      }
      if (gone) break;
    }
  }
}

}  // namespace kittwin::serve
