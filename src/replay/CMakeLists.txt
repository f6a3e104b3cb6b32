# replay: recorded frames played back as an RgbdCamera (depth.png + camera.json folders).
kittwin_add_library(kittwin_replay
  SOURCES replay_camera.cc
  DEPS kittwin_hw kittwin_common opencv_core opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
