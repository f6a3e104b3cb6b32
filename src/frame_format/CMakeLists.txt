# kittwin_frame_format: the recorded-frame folder (depth.png + camera.json [+ color.png]), read and
# written here only: by render and the vision dump (writers), replay and the vision command
# (readers). Sits on common with OpenCV's PNG codec and JSON; no other kittwin library.
kittwin_add_library(kittwin_frame_format
  SOURCES frame_folder.cc
  DEPS kittwin_common opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
