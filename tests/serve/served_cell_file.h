// The test rehearsal cell (tests/real/peers/rehearsal_cell.yaml) rewritten to name a ServedTwin:
// its ports on 127.0.0.1, its camera, time scale 1 and timeouts for a loaded test machine.
// With raised_caps, the speed caps are 1 rad/s and 1 m/s, so a whole iteration runs quickly.
#pragma once

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "common/file_io.h"
#include "serve/served_twin.h"

namespace kittwin::serve {

inline std::filesystem::path ServedCellFile(const ServedTwin& twin,
                                            const std::filesystem::path& dir, bool raised_caps) {
  std::string y = ReadTextFile("tests/real/peers/rehearsal_cell.yaml");
  auto set = [&y](const std::string& re, const std::string& to) {
    y = std::regex_replace(y, std::regex(re), to);
  };
  set("\\.\\./\\.\\./\\.\\./assets", std::string(KITTWIN_SOURCE_DIR) + "/assets");
  set("192\\.168\\.1\\.1[01]", "127.0.0.1");
  set("rtde_port: 30004", "rtde_port: " + std::to_string(twin.rtde_port()));
  set("script_port: 30002", "script_port: " + std::to_string(twin.script_port()));
  set("port: 502", "port: " + std::to_string(twin.modbus_port()));
  set("device: any", "device: \"tcp:127.0.0.1:" + std::to_string(twin.camera_port()) + "\"");
  set("time_scale: 4.0", "time_scale: 1.0");
  set("watchdog_s: 0.1 ", "watchdog_s: 0.5 ");
  set("settle_timeout_s: 2.0", "settle_timeout_s: 30");
  set("response_timeout_s: 0.5", "response_timeout_s: 2.0");
  set("frame_timeout_s: 2.0", "frame_timeout_s: 30");
  if (raised_caps) {
    set("max_joint_speed_rad_s: 0.5 ", "max_joint_speed_rad_s: 1.0 ");
    set("max_tcp_speed_m_s: 0.25", "max_tcp_speed_m_s: 1.0");
  }
  const std::filesystem::path p = dir / "cell.yaml";
  std::ofstream(p) << y;
  return p;
}

}  // namespace kittwin::serve
