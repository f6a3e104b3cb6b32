# kittwin_task: the kitting strategy against the hw interfaces, vision and planning only.
# It must NEVER link physics, render, scene (truth) or a hw backend: checked below at configure
# time and by tests/task/task_layering_test (sources) so that no success rate is ever a lie.
set(KITTWIN_TASK_SOURCES strategy_params.cc task_report.cc order.cc moves.cc obstacles.cc hand.cc
    look.cc grasp.cc place.cc task_geometry.cc hand_fit.cc measured_limits.cc
    kitting_task.cc)
set(KITTWIN_TASK_DEPS kittwin_hw kittwin_robot kittwin_geometry kittwin_common Eigen3::Eigen)
if(TARGET kittwin_vision)
  list(APPEND KITTWIN_TASK_SOURCES vision_perception.cc camera_calibration.cc)
  list(APPEND KITTWIN_TASK_DEPS kittwin_vision)
endif()
if(TARGET kittwin_planning AND EXISTS ${PROJECT_SOURCE_DIR}/src/planning/planner.cc
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/planning_motion.cc)
  list(APPEND KITTWIN_TASK_SOURCES planning_motion.cc)
  list(APPEND KITTWIN_TASK_DEPS kittwin_planning)
endif()
kittwin_add_library(kittwin_task SOURCES ${KITTWIN_TASK_SOURCES} DEPS ${KITTWIN_TASK_DEPS})

# The layering rule, enforced: walk the link closure of kittwin_task. No truth or backend library
# may be linked at all; Bullet may be linked by planning's sources (a $<LINK_ONLY:> entry) but never
# reach the task's compile interface, so no task source can include a Bullet header.
function(kittwin_task_forbidden_check target)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    set(link_only FALSE)
    if(t MATCHES "^\\$<LINK_ONLY:(.*)>$")
      set(t ${CMAKE_MATCH_1})
      set(link_only TRUE)
    endif()
    if(t MATCHES "^kittwin_(physics|render|scene|sim|real|replay|bench)$")
      message(FATAL_ERROR "kittwin_task links ${t}: the task may not see ground truth "
                          "(physics, render, scene) or a hardware backend")
    endif()
    if(NOT link_only AND t MATCHES "(BULLET|Bullet|LinearMath)")
      message(FATAL_ERROR "kittwin_task's include path carries ${t}: the task may not include "
                          "the physics engine's headers (link it PRIVATE where it is used)")
    endif()
    if(t IN_LIST seen OR NOT TARGET ${t})
      continue()
    endif()
    list(APPEND seen ${t})
    if(t STREQUAL target)
      get_target_property(deps ${t} LINK_LIBRARIES)
    else()
      get_target_property(deps ${t} INTERFACE_LINK_LIBRARIES)
    endif()
    if(deps)
      if(link_only)
        list(TRANSFORM deps PREPEND "$<LINK_ONLY:")
        list(TRANSFORM deps APPEND ">")
      endif()
      list(APPEND todo ${deps})
    endif()
  endwhile()
endfunction()
kittwin_task_forbidden_check(kittwin_task)
