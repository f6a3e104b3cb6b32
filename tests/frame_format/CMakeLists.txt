# tests/frame_format: the recorded-frame folder's rules, one file.
kittwin_add_test(frame_folder_test SOURCES frame_folder_test.cc
                 DEPS kittwin_frame_format nlohmann_json::nlohmann_json LABELS unit)
