kittwin_add_test(mesh_io_test SOURCES mesh_io_test.cc DEPS kittwin_mesh_io)
