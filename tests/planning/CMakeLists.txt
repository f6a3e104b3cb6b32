kittwin_add_test(collision_scene_test SOURCES collision_scene_test.cc DEPS kittwin_planning
                 LABELS unit)
kittwin_add_test(planner_test SOURCES planner_test.cc DEPS kittwin_planning LABELS integration)
kittwin_add_test(cartesian_test SOURCES cartesian_test.cc DEPS kittwin_planning LABELS unit)
kittwin_add_test(time_parameterization_test SOURCES time_parameterization_test.cc
                 DEPS kittwin_planning LABELS unit)
