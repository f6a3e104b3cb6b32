# hw: the interfaces (kittwin_hw), and one library per backend.
kittwin_add_library(kittwin_hw
  SOURCES arm.cc gripper.cc
  DEPS kittwin_common Eigen3::Eigen)

foreach(backend sim real replay)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/CMakeLists.txt)
    add_subdirectory(${backend})
  endif()
endforeach()
