# offboard/scenario: scenario files, parsed and checked (hrp2_scenario; no
# MuJoCo is called, no process started: offboard/launch runs them).
find_package(yaml-cpp REQUIRED)
add_library(hrp2_scenario
  scenario_parser.cpp
  scenario_flags.cpp
  target_schedule.cpp)
target_include_directories(hrp2_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_scenario PUBLIC hrp2_judge hrp2_task PRIVATE yaml-cpp)
hrp2_target_defaults(hrp2_scenario)
# The shipped scenarios, beside the task files they run.
target_compile_definitions(hrp2_scenario PUBLIC HRP2_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/offboard/task/scenarios")
