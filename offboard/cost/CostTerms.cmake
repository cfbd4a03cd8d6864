# offboard/cost/CostTerms.cmake — hrp2_cost_terms, the residual terms alone
# (MuJoCo, no solver): what the task file's term types build
# (offboard/task/TaskSpec.cmake). Included by offboard/cost/CMakeLists.txt and
# by the fuzz tree (tests/fuzz), which builds the task parser without the solver.
include_guard(GLOBAL)
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
add_library(hrp2_cost_terms
  ${CMAKE_CURRENT_LIST_DIR}/frame_terms.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capture_point_term.cpp
  ${CMAKE_CURRENT_LIST_DIR}/foothold_term.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_terms.cpp)
target_include_directories(hrp2_cost_terms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_cost_terms PUBLIC mujoco::mujoco)
hrp2_target_defaults(hrp2_cost_terms)
hrp2_solver_arch(hrp2_cost_terms)
