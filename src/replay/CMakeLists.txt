# replay: recorded frame folders (src/frame_format) played back as an RgbdCamera.
kittwin_add_library(kittwin_replay
  SOURCES replay_camera.cc
  DEPS kittwin_hw kittwin_common PRIVATE_DEPS kittwin_frame_format)
