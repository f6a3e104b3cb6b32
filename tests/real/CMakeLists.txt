# tests/real: the real cell backend. Protocol tests talk to peers on 127.0.0.1 that the tests start
# themselves (src/serve): a UR controller (RTDE + script port) and a Robotiq gripper (libmodbus
# server); the twin behind those peers runs the real backend's protocols against src/sim.
if(TARGET kittwin_real)
  # The peers are src/serve's (kittwin serve is made of them).
  add_library(kittwin_real_test_peers INTERFACE)
  target_link_libraries(kittwin_real_test_peers INTERFACE kittwin_serve)

  kittwin_add_test(rtde_protocol_test SOURCES rtde_protocol_test.cc DEPS kittwin_real)
  kittwin_add_test(ur_control_script_test SOURCES ur_control_script_test.cc DEPS kittwin_real)
  kittwin_add_test(motion_guard_test SOURCES motion_guard_test.cc DEPS kittwin_real)
  kittwin_add_test(ur_script_writer_test SOURCES ur_script_writer_test.cc DEPS kittwin_real)
  kittwin_add_test(dry_run_arm_test SOURCES dry_run_arm_test.cc DEPS kittwin_real)
  kittwin_add_test(interrupt_gate_test SOURCES interrupt_gate_test.cc DEPS kittwin_real)
  kittwin_add_test(robotiq_registers_test SOURCES robotiq_registers_test.cc DEPS kittwin_real)
  if(TARGET kittwin_scene)
    # Also loads scenes/real_cell.example.yaml through the scene loader.
    kittwin_add_test(real_config_test SOURCES real_config_test.cc DEPS kittwin_real kittwin_scene)
    target_compile_definitions(real_config_test PRIVATE KITTWIN_HAVE_SCENE=1)
  else()
    kittwin_add_test(real_config_test SOURCES real_config_test.cc DEPS kittwin_real)
  endif()
  kittwin_add_test(rtde_client_test SOURCES rtde_client_test.cc
                   DEPS kittwin_real_test_peers LABELS integration)
  kittwin_add_test(ur_arm_test SOURCES ur_arm_test.cc DEPS kittwin_real_test_peers LABELS integration)
  kittwin_add_test(robotiq_gripper_test SOURCES robotiq_gripper_test.cc
                   DEPS kittwin_real_test_peers LABELS integration)
  kittwin_add_test(openni_camera_test SOURCES openni_camera_test.cc DEPS kittwin_real
                   LABELS integration)
endif()

if(TARGET kittwin_real AND TARGET kittwin_sim AND TARGET kittwin_scene)
  add_library(kittwin_real_test_sim_peers INTERFACE)
  target_link_libraries(kittwin_real_test_sim_peers INTERFACE kittwin_serve kittwin_sim)
  kittwin_add_test(twin_behind_peers_test SOURCES twin_behind_peers_test.cc
                   DEPS kittwin_real_test_sim_peers kittwin_scene LABELS integration)
  kittwin_add_test(real_cell_example_test SOURCES real_cell_example_test.cc
                   DEPS kittwin_real kittwin_scene LABELS integration)
  add_dependencies(real_cell_example_test kittwin)
  if(TARGET kittwin_task AND TARGET kittwin_bench)
    kittwin_add_test(rehearsal_test SOURCES rehearsal_test.cc
                     DEPS kittwin_real_test_sim_peers kittwin_task kittwin_bench LABELS integration)
  endif()
endif()
