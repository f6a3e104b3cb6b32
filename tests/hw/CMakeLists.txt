# tests/hw: hardware interfaces and backends (owner of this file: HW helper; others append their
# section with minimal edits). Protocol tests talk to peers on 127.0.0.1 that the tests start
# themselves (tests/hw/peers): a UR controller (RTDE + script port) and a Robotiq gripper
# (libmodbus server).

# Real cell backend (HW) and its test peers: real protocols, simulated far end.
if(TARGET kittwin_hw_real)
  add_library(kittwin_hw_test_peers STATIC peers/ur_controller_peer.cc peers/robotiq_gripper_peer.cc)
  target_include_directories(kittwin_hw_test_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/peers)
  target_link_libraries(kittwin_hw_test_peers PUBLIC kittwin_hw_real PkgConfig::MODBUS
                        Threads::Threads)

  kittwin_add_test(real_rtde_protocol_test SOURCES real_rtde_protocol_test.cc DEPS kittwin_hw_real)
  kittwin_add_test(real_ur_control_script_test SOURCES real_ur_control_script_test.cc
                   DEPS kittwin_hw_real)
  kittwin_add_test(real_motion_guard_test SOURCES real_motion_guard_test.cc DEPS kittwin_hw_real)
  kittwin_add_test(real_ur_script_writer_test SOURCES real_ur_script_writer_test.cc
                   DEPS kittwin_hw_real)
  kittwin_add_test(real_dry_run_arm_test SOURCES real_dry_run_arm_test.cc DEPS kittwin_hw_real)
  kittwin_add_test(real_robotiq_registers_test SOURCES real_robotiq_registers_test.cc
                   DEPS kittwin_hw_real)
  if(TARGET kittwin_scene)
    # Also loads scenes/real_cell.example.yaml through the scene loader.
    kittwin_add_test(real_real_config_test SOURCES real_real_config_test.cc
                     DEPS kittwin_hw_real kittwin_scene)
    target_compile_definitions(real_real_config_test PRIVATE KITTWIN_HAVE_SCENE=1)
  else()
    kittwin_add_test(real_real_config_test SOURCES real_real_config_test.cc DEPS kittwin_hw_real)
  endif()
  kittwin_add_test(real_rtde_client_test SOURCES real_rtde_client_test.cc
                   DEPS kittwin_hw_test_peers LABELS integration)
  kittwin_add_test(real_ur_arm_test SOURCES real_ur_arm_test.cc
                   DEPS kittwin_hw_test_peers LABELS integration)
  kittwin_add_test(real_robotiq_gripper_test SOURCES real_robotiq_gripper_test.cc
                   DEPS kittwin_hw_test_peers LABELS integration)
  kittwin_add_test(real_openni_camera_test SOURCES real_openni_camera_test.cc
                   DEPS kittwin_hw_real LABELS integration)
endif()

# The twin behind the peers (HW): the real backends' protocols against hw/sim.
if(TARGET kittwin_hw_real AND TARGET kittwin_hw_sim AND TARGET kittwin_scene)
  add_library(kittwin_hw_test_sim_peers STATIC peers/sim_backed_models.cc)
  target_link_libraries(kittwin_hw_test_sim_peers PUBLIC kittwin_hw_test_peers kittwin_hw_sim)
  kittwin_add_test(real_twin_behind_peers_test SOURCES real_twin_behind_peers_test.cc
                   DEPS kittwin_hw_test_sim_peers kittwin_scene LABELS integration)
  if(TARGET kittwin_task AND TARGET kittwin_bench)
    kittwin_add_test(real_rehearsal_test SOURCES real_rehearsal_test.cc
                     DEPS kittwin_hw_test_sim_peers kittwin_task kittwin_bench LABELS integration)
  endif()
endif()

# Replayed recordings (HW).
if(TARGET kittwin_hw_replay)
  kittwin_add_test(replay_replay_camera_test SOURCES replay_replay_camera_test.cc
                   DEPS kittwin_hw_replay)
endif()

# Simulated hardware (PHYSICS):
if(TARGET kittwin_hw_sim)
  kittwin_add_test(sim_gripper_test SOURCES sim_gripper_test.cc DEPS kittwin_hw_sim LABELS integration)
endif()

# The simulated Carmine (CAMERA): renders with OSMesa, so integration (Mesa under ASan).
if(TARGET kittwin_hw_sim)
  kittwin_add_test(sim_camera_test SOURCES sim_camera_test.cc DEPS kittwin_hw_sim
                   LABELS integration)
endif()
if(TARGET kittwin_hw_sim)
  kittwin_add_test(sim_arm_test SOURCES sim_arm_test.cc DEPS kittwin_hw_sim LABELS integration)
endif()
