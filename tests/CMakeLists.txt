foreach(d common frame_format geometry mesh_io scene robot physics render vision planning hw sim real
    replay serve task bench app tools regression)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
