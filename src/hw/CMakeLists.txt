# hw: the contracts only (Arm, Gripper, RgbdCamera, Clock). The backends behind them are their own
# libraries in src/sim, src/real and src/replay. arm.h speaks in robot/joint_trajectory.h's terms.
kittwin_add_library(kittwin_hw
  SOURCES arm.cc gripper.cc
  DEPS kittwin_common kittwin_robot Eigen3::Eigen)
