# The kittwin program: main.cc plus one cmd_<name>.cc per subcommand (self-registering).
file(GLOB KITTWIN_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(kittwin main.cc ${KITTWIN_COMMAND_SOURCES})
kittwin_use_pch(kittwin)
# The subcommands are compiled together, 7 to a unit: each instantiates the same CLI11 and JSON
# code, which one unit then does once (docs/performance.md "Building").
if(KITTWIN_UNITY)
  set_target_properties(kittwin PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
endif()
target_include_directories(kittwin PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(kittwin PRIVATE kittwin_common CLI11::CLI11)
# Every library that exists is linked; the app is the one place that sees them all.
foreach(lib kittwin_frame_format kittwin_geometry kittwin_mesh_io kittwin_scene kittwin_robot kittwin_physics kittwin_render
            kittwin_vision kittwin_planning kittwin_hw kittwin_sim kittwin_real
            kittwin_replay kittwin_serve kittwin_task kittwin_bench)
  if(TARGET ${lib})
    target_link_libraries(kittwin PRIVATE ${lib})
  endif()
endforeach()
