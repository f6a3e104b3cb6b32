#include "real/real_cell.h"

namespace kittwin::real {

RealCell ConnectRealCell(const RealCellConfig& config, bool open_camera) {
  RealCell cell;
  cell.X_FC = config.X_FC;
  cell.clock = std::make_unique<SteadyClock>();
  cell.arm = std::make_unique<UrArm>(config.arm);
  cell.arm->Connect();
  cell.gripper = std::make_unique<RobotiqGripper>(config.gripper);
  cell.gripper->Connect();
  if (open_camera) {
    if (const auto net = ParseNetCameraDevice(config.camera.device)) {
      auto camera = std::make_unique<NetCamera>(net->first, net->second,
                                                config.camera.frame_timeout_s);
      camera->Open();
      cell.camera = std::move(camera);
    } else {
      auto camera = std::make_unique<OpenniCamera>(config.camera);
      camera->Open();
      cell.camera = std::move(camera);
    }
  }
  return cell;
}

}  // namespace kittwin::real
