kittwin_add_test(collision_scene_test SOURCES collision_scene_test.cc DEPS kittwin_planning
                 LABELS unit)
kittwin_add_test(planner_test SOURCES planner_test.cc DEPS kittwin_planning LABELS integration)
