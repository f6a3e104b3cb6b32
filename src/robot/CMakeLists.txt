# kittwin_robot: URDF model loading (urdfdom), tree forward kinematics, UR10 DH forward and
# analytic inverse kinematics, Robotiq 3-finger kinematics. Depends on common only.
kittwin_add_library(kittwin_robot
  SOURCES robot_model.cc urdf_loader.cc forward_kinematics.cc ur10_kinematics.cc
          gripper_kinematics.cc gripper_geometry.cc
  DEPS kittwin_common urdfdom::urdfdom_model Eigen3::Eigen)
