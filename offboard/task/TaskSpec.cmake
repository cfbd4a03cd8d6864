# offboard/task/TaskSpec.cmake — hrp2_task_spec: task files to TaskSpec and
# the term types (term_types.h, terms/*.cpp: their fields, checks and
# builders), on the cost terms alone (no solver). Included by
# offboard/task/CMakeLists.txt and by the fuzz tree (tests/fuzz), whose
# task_yaml harness fuzzes this parser with the shipped types.
include_guard(GLOBAL)
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
include(${PROJECT_SOURCE_DIR}/offboard/cost/CostTerms.cmake)
find_package(yaml-cpp REQUIRED)
# A family of term types is one file in terms/ (tasks/README.md, "Adding a cost term").
file(GLOB _hrp2_term_families CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/terms/*.cpp)
add_library(hrp2_task_spec
  ${CMAKE_CURRENT_LIST_DIR}/task_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/schedule_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/contact_schedule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/yaml_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/term_types.cpp
  ${CMAKE_CURRENT_LIST_DIR}/term_builder.cpp
  ${_hrp2_term_families})
target_include_directories(hrp2_task_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_task_spec PUBLIC hrp2_cost_terms hrp2_model hrp2_rtcore yaml-cpp)
hrp2_target_defaults(hrp2_task_spec)
hrp2_solver_arch(hrp2_task_spec)
