# tests/sim: the simulated cell behind the hw contracts. The arm, gripper and camera step the
# Bullet world and render with OSMesa, so all are integration tests (Mesa under ASan).
if(TARGET kittwin_sim)
  kittwin_add_test(sim_gripper_test SOURCES sim_gripper_test.cc DEPS kittwin_sim kittwin_bench LABELS integration)
  kittwin_add_test(sim_camera_test SOURCES sim_camera_test.cc DEPS kittwin_sim LABELS integration)
  kittwin_add_test(sim_arm_test SOURCES sim_arm_test.cc DEPS kittwin_sim LABELS integration)
  kittwin_add_test(cell_errors_test SOURCES cell_errors_test.cc DEPS kittwin_sim)
endif()
