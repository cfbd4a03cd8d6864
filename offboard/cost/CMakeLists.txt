# offboard/cost: residual terms and their weighted sums (hrp2_cost).
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
add_library(hrp2_cost
  frame_terms.cpp
  capture_point_term.cpp
  joint_terms.cpp
  cost_function.cpp)
target_include_directories(hrp2_cost PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_cost PUBLIC hrp2_solver mujoco::mujoco PRIVATE Eigen3::Eigen)
hrp2_target_defaults(hrp2_cost)
hrp2_solver_arch(hrp2_cost)
