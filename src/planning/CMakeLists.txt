# kittwin_planning: Bullet collision scene (collision detection only), OMPL joint-space planning,
# Cartesian moves, time parameterisation. Sits on robot + geometry only (no scene, no physics).
kittwin_add_library(kittwin_planning
  SOURCES collision_scene.cc planner.cc cartesian.cc time_parameterization.cc
  DEPS kittwin_robot kittwin_geometry kittwin_common kittwin_ompl PkgConfig::BULLET)
