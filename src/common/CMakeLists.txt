kittwin_add_library(kittwin_common
  SOURCES error.cc log.cc rng.cc file_io.cc pose.cc params.cc
  DEPS Eigen3::Eigen)
