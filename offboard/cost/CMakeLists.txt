# offboard/cost: residual terms (hrp2_cost_terms, CostTerms.cmake) and their
# weighted sums, the solver's objective (hrp2_cost).
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/CostTerms.cmake)
add_library(hrp2_cost
  cost_function.cpp)
target_include_directories(hrp2_cost PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_cost PUBLIC hrp2_cost_terms hrp2_solver mujoco::mujoco PRIVATE Eigen3::Eigen)
hrp2_target_defaults(hrp2_cost)
hrp2_solver_arch(hrp2_cost)
