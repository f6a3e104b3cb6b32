# serve: the twin as a controller (kittwin serve) and the peers it is made of: a UR controller
# (RTDE + script port, emulating kittwin_control) and a Robotiq gripper (Modbus TCP) on 127.0.0.1,
# with a simple model or the simulated cell behind them. Above sim and real (it serves the real
# backend's protocols from the twin), below bench and app. The real backend's tests use the peers.
if(TARGET kittwin_real)
  set(KITTWIN_SERVE_SOURCES ur_controller_peer.cc robotiq_gripper_peer.cc)
  set(KITTWIN_SERVE_DEPS kittwin_real PkgConfig::MODBUS Threads::Threads)
  if(TARGET kittwin_sim AND TARGET kittwin_scene)
    list(APPEND KITTWIN_SERVE_SOURCES sim_backed_models.cc served_twin.cc)
    list(APPEND KITTWIN_SERVE_DEPS kittwin_sim kittwin_scene)
  endif()
  kittwin_add_library(kittwin_serve SOURCES ${KITTWIN_SERVE_SOURCES} DEPS ${KITTWIN_SERVE_DEPS})
endif()
