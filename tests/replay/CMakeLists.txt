# tests/replay: recorded frames played back as an RgbdCamera.
if(TARGET kittwin_replay)
  kittwin_add_test(replay_camera_test SOURCES replay_camera_test.cc DEPS kittwin_replay opencv_core opencv_imgcodecs)
endif()
