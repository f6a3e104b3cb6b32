# kittwin_sim: the simulated cell behind the hw interfaces (physics world, arm, gripper, clock).
if(TARGET kittwin_physics)
  kittwin_add_library(kittwin_sim
    SOURCES sim_clock.cc sim_arm.cc sim_gripper.cc sim_cell.cc sim_camera.cc cell_errors.cc
            calibration_plate.cc
    DEPS kittwin_hw kittwin_physics kittwin_render kittwin_scene)
endif()
