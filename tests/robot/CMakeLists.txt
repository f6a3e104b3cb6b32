kittwin_add_test(robot_model_test SOURCES robot_model_test.cc DEPS kittwin_robot LABELS unit)
kittwin_add_test(urdf_loader_test SOURCES urdf_loader_test.cc DEPS kittwin_robot LABELS unit)
kittwin_add_test(forward_kinematics_test SOURCES forward_kinematics_test.cc DEPS kittwin_robot
                 LABELS unit)
kittwin_add_test(ur10_kinematics_test SOURCES ur10_kinematics_test.cc DEPS kittwin_robot
                 LABELS unit)
kittwin_add_test(gripper_kinematics_test SOURCES gripper_kinematics_test.cc DEPS kittwin_robot
                 LABELS unit)
kittwin_add_test(gripper_geometry_test SOURCES gripper_geometry_test.cc DEPS kittwin_robot
                 LABELS unit)
