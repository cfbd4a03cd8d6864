# offboard/task: task files (YAML), their binding to a model, phases (hrp2_task).
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/TaskSpec.cmake)
add_library(hrp2_task
  task_builder.cpp
  task.cpp
  planning_model.cpp
  task_instance.cpp)
target_include_directories(hrp2_task PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_task PUBLIC hrp2_task_spec hrp2_cost hrp2_solver hrp2_model hrp2_policy)
hrp2_target_defaults(hrp2_task)
hrp2_solver_arch(hrp2_task)
# Where the shipped task files live (hrp2-mpc's default --task folder, tests).
target_compile_definitions(hrp2_task PUBLIC HRP2_TASK_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tasks")
