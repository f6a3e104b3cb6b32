# kittwin_physics: the Bullet world of the cell (double precision Bullet, docs/architecture.md).
if(TARGET kittwin_scene AND TARGET kittwin_robot)
  kittwin_add_library(kittwin_physics
    SOURCES contact_normals.cc prism_shapes.cc cell_dynamics_world.cc world_build.cc
            robot_build.cc world.cc world_contacts.cc joint_drive.cc
    DEPS kittwin_scene kittwin_robot PkgConfig::BULLET PRIVATE_DEPS kittwin_mesh_io)
endif()
