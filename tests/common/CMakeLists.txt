kittwin_add_test(rng_test SOURCES rng_test.cc DEPS kittwin_common)
kittwin_add_test(pose_test SOURCES pose_test.cc DEPS kittwin_common)
kittwin_add_test(file_io_test SOURCES file_io_test.cc DEPS kittwin_common)
kittwin_add_test(params_test SOURCES params_test.cc DEPS kittwin_common)
