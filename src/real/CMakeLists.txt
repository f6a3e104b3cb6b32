# real: the real cell backend (UR10 over RTDE + URScript, Robotiq 3F over Modbus TCP,
# Carmine over OpenNI2). The URScript control program is embedded at build time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/kittwin_control.script KITTWIN_CONTROL_SCRIPT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/kittwin_control.script)
configure_file(kittwin_control_script.cc.in ${CMAKE_CURRENT_BINARY_DIR}/kittwin_control_script.cc
               @ONLY)

kittwin_add_library(kittwin_real
  SOURCES tcp_socket.cc rtde_protocol.cc rtde_client.cc ur_control_script.cc
          ${CMAKE_CURRENT_BINARY_DIR}/kittwin_control_script.cc motion_guard.cc
          ur_script_writer.cc ur_arm.cc dry_run_arm.cc robotiq_registers.cc robotiq_gripper.cc
          openni_camera.cc real_config.cc real_clock.cc real_cell.cc interrupt_gate.cc net_camera.cc
  DEPS kittwin_hw kittwin_robot kittwin_common Eigen3::Eigen Threads::Threads PkgConfig::MODBUS
       PkgConfig::OPENNI2)
