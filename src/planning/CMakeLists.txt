# kittwin_planning: Bullet collision scene (collision detection only), OMPL joint-space planning,
# Cartesian moves, time parameterisation. Sits on robot + geometry only (no scene, no physics).
# Bullet and OMPL are private: no planning header includes them, so the task's include path and
# link interface do not carry the physics engine.
kittwin_add_library(kittwin_planning
  SOURCES collision_scene.cc planner.cc cartesian.cc time_parameterization.cc
  DEPS kittwin_robot kittwin_geometry kittwin_common
  PRIVATE_DEPS kittwin_ompl PkgConfig::BULLET)
