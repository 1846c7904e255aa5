# Control core: the paper's algorithm as a pure library (Eigen only).
snake_dc_add_library(controller_core
  SOURCES src/types.cpp src/controller_params.cpp src/activation_windows.cpp
          src/shape_admittance.cpp src/directional_compliance_controller.cpp src/joint_state_step.cpp
          src/gait_library.cpp src/teleop.cpp
  PUBLIC_LIBS Eigen3::Eigen)
