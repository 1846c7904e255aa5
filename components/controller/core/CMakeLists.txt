# Control core: the paper's algorithm as a pure library (Eigen and the geometry of how a body lies).
snake_dc_add_library(controller_core
  SOURCES src/types.cpp src/controller_params.cpp src/activation_windows.cpp
          src/shape_admittance.cpp src/directional_compliance_controller.cpp src/joint_state_step.cpp
          src/gait_library.cpp src/teleop.cpp src/body_odometry.cpp src/pose_filter.cpp src/traverse_goal.cpp
  PUBLIC_LIBS Eigen3::Eigen snake_dc::geometry)
