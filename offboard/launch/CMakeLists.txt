# offboard/launch: hrp2-launch, the experiments as one program (scenario
# files in, processes started and stopped, faults timed, RESULT lines out).
if(NOT TARGET hrp2_dds)
  message(STATUS "offboard/launch: no DDS link in this build: hrp2-launch not built")
  return()
endif()
add_library(hrp2_launch
  child_process.cpp
  domain_lease.cpp
  solver_clock.cpp
  run_plan.cpp
  run_once.cpp
  identify.cpp
  run_matrix.cpp
  main_job.cpp
  studies.cpp
  view_impact.cpp)
target_include_directories(hrp2_launch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_launch PUBLIC hrp2_scenario hrp2_judge hrp2_dds hrp2_csv Threads::Threads)
hrp2_target_defaults(hrp2_launch)
# The programs a run starts: this build's (generator expressions: resolved
# when the build is generated, whatever the order the folders are added in).
target_compile_definitions(hrp2_launch PRIVATE
  HRP2_BIN_RT="$<TARGET_FILE:hrp2-rt>"
  HRP2_BIN_MPC="$<TARGET_FILE:hrp2-mpc>"
  HRP2_BIN_SIM="$<TARGET_FILE:hrp2-sim>"
  HRP2_BIN_VDRIVES="$<$<TARGET_EXISTS:hrp2-vdrives>:$<TARGET_FILE:hrp2-vdrives>>"
  HRP2_BIN_VIEW="$<$<TARGET_EXISTS:hrp2-view>:$<TARGET_FILE:hrp2-view>>"
  HRP2_BIN_SYSID="$<TARGET_FILE:hrp2-sysid>"
  HRP2_BIN_TARGET="$<TARGET_FILE:hrp2-target>"
  HRP2_BIN_RENDER="$<$<TARGET_EXISTS:hrp2-render>:$<TARGET_FILE:hrp2-render>>"
  HRP2_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(hrp2-launch main.cpp)
target_link_libraries(hrp2-launch PRIVATE hrp2_launch CLI11::CLI11)
hrp2_target_defaults(hrp2-launch)
